// The quasi-static disturbance rejection of the ISMC kinds (src/run/feasibility.hpp,
// docs/equations.md C-6a): the bound from the gains and the model, what it predicts in a
// closed-loop run on either side of it, and the warnings of `uuvsim validate` and
// `uuvsim montecarlo`.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "config/scenario.hpp"
#include "run/feasibility.hpp"
#include "run/run.hpp"
#include "uuvsim_runner.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;
using uuvtrack_test::slurp;
using uuvtrack_test::TempFolder;
using uuvtrack_test::uuvsim;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = UUVTRACK_SOURCE_DIR;
constexpr int kYaw = 5;

const DisturbanceRejection& find(const std::vector<DisturbanceRejection>& all, ControllerKind kind,
                                 int channel) {
  for (const DisturbanceRejection& r : all)
    if (r.kind == kind && r.channel == channel) return r;
  FAIL("no entry for channel " << channel);
  return all.front();
}

}  // namespace

TEST_CASE("disturbance rejection: the two loops' sliding authorities from gains and model",
          "[sim][feasibility]") {
  const Scenario sc = loadScenario((kRoot / "scenarios/bluerov2_helix.yaml").string());
  const ControllerParams<double>& p = sc.controller(ControllerKind::kDlismc);
  // Yaw of the Heavy: M_rr = I_z + added mass N_r (vehicles/bluerov2_heavy.yaml).
  const double M_rr =
      sc.general_controller_model.Iz + sc.general_controller_model.added_mass.matrix()(5, 5);
  CHECK(M_rr == Approx(0.28).epsilon(1e-12));
  const DisturbanceRejection r = find(disturbanceRejection(sc), ControllerKind::kDlismc, kYaw);
  const double a_s = M_rr * p.ismc.speed.eps(kYaw) / p.ismc.speed.alpha1(kYaw);
  const double k_s = M_rr * p.ismc.speed.alpha2(kYaw) / p.ismc.speed.alpha1(kYaw);
  const double a_l = p.ismc.location.eps(kYaw) / p.ismc.location.alpha1(kYaw);
  CHECK(r.speed == Approx(a_s).epsilon(1e-12));
  CHECK(r.rejected() == Approx(a_s + k_s * a_l).epsilon(1e-12));
  CHECK(r.disturbance == Approx(std::abs(sc.disturbance.amplitude(kYaw))));
  // Past the bound the pose error grows by 1/(k_s K_l) per unit of disturbance.
  CHECK(r.poseError(0.99 * r.rejected()) == 0);
  const double K_l = p.ismc.location.alpha2(kYaw) / p.ismc.location.alpha1(kYaw);
  CHECK(r.poseError(r.rejected() + 0.1) == Approx(0.1 / (k_s * K_l)).epsilon(1e-9));
  // A passive DoF (the standard BlueROV2's pitch) has no entry.
  const Scenario std6 = loadScenario((kRoot / "scenarios/bluerov2_std_helix.yaml").string());
  for (const DisturbanceRejection& e : disturbanceRejection(std6)) CHECK(e.channel != 4);
}

TEST_CASE("disturbance rejection: the bound separates a held heading from a lost one",
          "[sim][feasibility]") {
  // The Heavy's helix with every disturbance amplitude scaled by s: below the yaw channel's
  // rejection factor DLISMC keeps its heading within the file's claim; 25 % above it the
  // heading error over the final window exceeds 0.5 rad (the quasi-static bound predicts a
  // lost heading; the sinusoid's peaks are what is held at the bound).
  const Scenario nominal = loadScenario((kRoot / "scenarios/bluerov2_helix.yaml").string());
  const DisturbanceRejection r = find(disturbanceRejection(nominal), ControllerKind::kDlismc, kYaw);
  REQUIRE(r.factor() > 1);  // the shipped file is inside its bound
  for (const double s : {0.95 * r.factor(), 1.25 * r.factor()}) {
    Scenario sc = nominal;
    sc.disturbance.amplitude *= s;
    RunOptions o;
    o.keep_rows = false;
    const RunResult run = runScenario(sc, ControllerKind::kDlismc, o);
    REQUIRE(run.ok);
    const double angle = run.errors[ErrorFigure::kAngle].final_max;
    INFO("disturbance x" << s << " (rejection factor " << r.factor() << "): angle " << angle);
    if (s < r.factor())
      CHECK(angle <= nominal.claims[ErrorFigure::kAngle]);
    else
      CHECK(angle > 0.5);
  }
}

TEST_CASE("disturbance rejection: every shipped scenario is inside its bound",
          "[sim][feasibility]") {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kRoot / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario sc = loadScenario(entry.path().string());
    for (const DisturbanceRejection& r : disturbanceRejection(sc)) {
      INFO(entry.path().filename().string() << ": " << disturbanceRejectionMessage(r));
      CHECK(r.met());
    }
    ++files;
  }
  CHECK(files >= 10);
}

TEST_CASE("disturbance rejection: validate and montecarlo warn where the bound is passed",
          "[sim][feasibility]") {
  const TempFolder dir("rejection");
  const fs::path helix = kRoot / "scenarios/bluerov2_helix.yaml";
  std::string text = slurp(helix);
  const std::string nominal = "amplitude: [5, 4.5, 4, 1, 0.5, 1.5]";
  const auto at = text.find(nominal);
  REQUIRE(at != std::string::npos);
  text.replace(at, nominal.size(), "amplitude: [5, 4.5, 4, 1, 0.5, 3]");
  const auto veh = text.find("../vehicles/");
  REQUIRE(veh != std::string::npos);
  text.replace(veh, 12, (kRoot / "vehicles").string() + "/");
  const fs::path strong = dir.write("strong.yaml", text);

  std::string log;
  CHECK(uuvsim(dir.dir, "validate '" + strong.string() + "'", log) ==
        0);  // a warning, not an error
  CHECK(log.find("dlismc rejects at most") != std::string::npos);
  CHECK(log.find("on tau_r") != std::string::npos);
  CHECK(log.find("C-6a") != std::string::npos);
  CHECK(uuvsim(dir.dir, "validate '" + helix.string() + "'", log) == 0);
  CHECK(log.find("rejects") == std::string::npos);

  // The study's largest disturbance factor against the bound (about 1.16 on the yaw channel
  // of the Heavy's gains): a warning at 2, none at 1.1.
  const std::string mc = "montecarlo '" + helix.string() + "' --runs 1 -q -c dlismc -o '" +
                         (dir.dir / "mc.json").string() + "'";
  CHECK(uuvsim(dir.dir, mc + " --disturbance-max 2", log) == 0);
  CHECK(log.find("dlismc rejects the disturbance on tau_r only up to a factor") !=
        std::string::npos);
  CHECK(uuvsim(dir.dir, mc + " --disturbance-max 1.1", log) == 0);
  CHECK(log.find("rejects the disturbance") == std::string::npos);
}

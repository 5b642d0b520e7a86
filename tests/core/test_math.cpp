#include <catch2/catch.hpp>

#include "uuvtrack/core/math.hpp"

using uuvtrack::sat;
using uuvtrack::wrapToPi;

TEMPLATE_TEST_CASE("sat() is the identity inside the boundary layer and +-1 outside", "[core]",
                   float, double) {
  using S = TestType;
  CHECK(sat(S(0.25)) == S(0.25));
  CHECK(sat(S(-1)) == S(-1));
  CHECK(sat(S(1)) == S(1));
  CHECK(sat(S(3.5)) == S(1));
  CHECK(sat(S(-7)) == S(-1));
}

TEMPLATE_TEST_CASE("wrapToPi() maps every angle into -pi <= a < pi", "[core]", float, double) {
  using S = TestType;
  const S pi = S(3.14159265358979323846);
  const S tol = std::is_same<S, float>::value ? S(1e-5) : S(1e-12);
  CHECK(wrapToPi(S(0.5)) == Approx(S(0.5)).margin(tol));
  CHECK(wrapToPi(S(3) * pi / S(2)) == Approx(-pi / S(2)).margin(tol));
  CHECK(wrapToPi(S(-3) * pi / S(2)) == Approx(pi / S(2)).margin(tol));
  CHECK(wrapToPi(S(7) * pi + S(0.1)) == Approx(-pi + S(0.1)).margin(S(10) * tol));
}

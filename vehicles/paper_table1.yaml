# The vehicle of Ju et al. 2025 (J. Mar. Sci. Eng. 13, 879), Table 1, in the paper's own
# model, eq. (6) (docs/equations.md, M-1 to M-8). These are the defaults of VehicleParams
# (include/uuvtrack/dynamics/vehicle_params.hpp) and the `preset: table1` of a scenario's
# `vehicle` section; tests/sim/test_vehicle_files.cpp checks that the three agree.
description: "Ju et al. 2025, Table 1 (the paper's eq. (6) model)"
vehicle_model: paper

vehicle:
  m0: 125        # [kg] mass including added mass, Table 1
  zG: 0.05       # [m] centre of gravity below the CO, Table 1
  g: 9.81        # [m/s^2], Table 1
  Ixx: 4.63      # [kg m^2], Table 1
  Iyy: 4.63      # [kg m^2], Table 1
  Izz: 4.63      # [kg m^2], Table 1
  Ip: 4.63       # [kg m^2] gyroscopic coefficient I_p = I_x, eq. (6)
  Iq: 4.63       # [kg m^2] I_q = I_y, eq. (6)
  Ir: 4.63       # [kg m^2] I_r = I_z, eq. (6)
  KQ: 0.027      # [-] propeller torque coefficient, Table 1
  KT: 0.063      # [-] propeller thrust coefficient, Table 1
  dt1: 148       # [N s^2/m^2] quadratic translational damping, Table 1
  dt2: 100       # [N s/m] linear translational damping, Table 1
  d1: 280        # [N m s^2] quadratic rotational damping, Table 1
  d2: 230        # [N m s] linear rotational damping, Table 1
  coriolis_factor: 2                 # [-] eq. (6) as printed (Fossen's rigid body: 1)
  reaction_torque: paper_factor      # roll input (1 + KQ/KT) tau_p, eq. (6)
  sway_roll_coupling: fossen         # M[v,p] = -m0 zG

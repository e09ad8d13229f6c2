// Eq. (25)-(26): the stationary-Earth injection state corrected for the Earth's rotation, after
// the fact, as the report does it (a flat-Earth approximation over the ground range: the
// injection point is taken at the launch latitude). The contract generalises Eq. (25) to any
// flight-path angle. The correction is an approximation: flown over the rotating Earth, the same tilt
// gives Problem 1 an inertial speed 1.5 % lower due east, up to 19 % at other azimuths
// (study/rotation_study.h).
#pragma once

namespace ascent {

constexpr double kEarthRotationRate_rad_s = 7.292116e-5;  // omega_E, the report's value

struct InertialInjection {
  double speed_m_s = 0.0;
  double flight_path_angle_rad = 0.0;
  double azimuth_rad = 0.0;      // 0 to 2 pi, from north through east
  double inclination_rad = 0.0;  // cos i = sin a cos L0 (Eq. 26)
  double rotation_speed_m_s = 0.0;  // v0 = omega_E (R + y1) cos L0
};

// v' and psi: the stationary-Earth speed and flight-path angle at injection; a0 the launch azimuth;
// L0 the launch latitude; y1 the altitude at which the rotation speed is taken.
InertialInjection inertial_injection(double speed_m_s, double flight_path_angle_rad, double launch_azimuth_rad,
                                     double latitude_rad, double earth_radius_m, double rotation_altitude_m,
                                     double rotation_rate_rad_s = kEarthRotationRate_rad_s);

}  // namespace ascent

#pragma once
/// Where a world sits on the Earth: the WGS-84 coordinates of its origin (x = y = 0 on the
/// ground). GPS readings are produced and consumed relative to it (ENU <-> WGS-84 conversions
/// are MRPT's, in the sensors and localisation modules).
namespace ibis {

struct GeodeticOrigin {
  double latitude_deg{52.2297};   ///< Warsaw (PIAP) by default
  double longitude_deg{21.0122};
  double height_m{100.0};         ///< ellipsoidal height
};

}  // namespace ibis

// A ground track (report/ground_track.h) as the files other tools read (interface.md, "Trajectory
// export"): KML 2.2 for Google Earth, CZML for Cesium. Pure: the text is returned, numbers in
// fmt's shortest round-trip form, so an export is byte for byte the same for the same run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "report/ground_track.h"

namespace ascent::report {

// KML 2.2 (namespace http://www.opengis.net/kml/2.2), a Document named `name` holding one
// Placemark per stage with a LineString of longitude,latitude,height (altitudeMode absolute),
// then a Placemark with a Point at each stage's end, named "ID end, t = T s".
std::string track_kml(const std::vector<TrackStage>& stages, const std::string& name);

// CZML: a JSON array of the document packet (name, version 1.0, a clock over the flight) and one
// entity whose position is Earth-fixed (referenceFrame FIXED) cartographicDegrees
// [t, lon, lat, h, ...] with t in seconds from `epoch_s` (Unix seconds, report/utc_time.h), with a
// path drawn behind it.
std::string track_czml(const std::vector<TrackStage>& stages, const std::string& name, std::int64_t epoch_s);

}  // namespace ascent::report

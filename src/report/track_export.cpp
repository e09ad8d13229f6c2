#include "report/track_export.h"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "base/json_writer.h"
#include "base/xml_text.h"
#include "report/utc_time.h"

namespace ascent::report {
namespace {

// KML's tuple: longitude,latitude,altitude, no spaces inside (KML 2.2, <coordinates>).
void append_coordinates(std::string& out, const TrackPoint& p) {
  fmt::format_to(std::back_inserter(out), "{},{},{}", p.longitude_deg, p.latitude_deg, p.height_m);
}

}  // namespace

std::string track_kml(const std::vector<TrackStage>& stages, const std::string& name) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n"
      "  <Document>\n";
  out += "    <name>" + xml_escaped(name, false) + "</name>\n";
  out +=
      "    <Style id=\"trajectory\">\n"
      "      <LineStyle><color>ff00c8ff</color><width>2</width></LineStyle>\n"
      "    </Style>\n";
  for (const TrackStage& stage : stages) {
    out += "    <Placemark>\n";
    out += "      <name>" + xml_escaped(stage.id, false) + "</name>\n";
    out += "      <styleUrl>#trajectory</styleUrl>\n";
    out += "      <LineString>\n";
    out += "        <altitudeMode>absolute</altitudeMode>\n";
    out += "        <coordinates>\n";
    for (const TrackPoint& p : stage.points) {
      out += "          ";
      append_coordinates(out, p);
      out += '\n';
    }
    out += "        </coordinates>\n";
    out += "      </LineString>\n";
    out += "    </Placemark>\n";
  }
  for (const TrackStage& stage : stages) {
    const TrackPoint& end = stage.points.back();
    out += "    <Placemark>\n";
    out += fmt::format("      <name>{} end, t = {} s</name>\n", xml_escaped(stage.id, false), end.time_s);
    out += "      <Point>\n";
    out += "        <altitudeMode>absolute</altitudeMode>\n";
    out += "        <coordinates>";
    append_coordinates(out, end);
    out += "</coordinates>\n";
    out += "      </Point>\n";
    out += "    </Placemark>\n";
  }
  out += "  </Document>\n</kml>\n";
  return out;
}

std::string track_czml(const std::vector<TrackStage>& stages, const std::string& name, std::int64_t epoch_s) {
  const double first_s = stages.front().points.front().time_s;
  const double last_s = stages.back().points.back().time_s;
  // The clock and the availability in whole seconds, widened outwards so no point falls outside.
  const std::string start = format_utc(epoch_s + static_cast<std::int64_t>(std::floor(first_s)));
  const std::string end = format_utc(epoch_s + static_cast<std::int64_t>(std::ceil(last_s)));
  const std::string epoch = format_utc(epoch_s);

  JsonWriter json;
  json.begin_array();
  json.begin_object();
  json.key("id").value("document");
  json.key("name").value(name);
  json.key("version").value("1.0");
  json.key("clock").begin_object();
  json.key("interval").value(start + "/" + end);
  json.key("currentTime").value(start);
  json.key("multiplier").value(10);
  json.key("range").value("CLAMPED");
  json.end_object();
  json.end_object();

  json.begin_object();
  json.key("id").value("trajectory");
  json.key("name").value(name);
  json.key("availability").value(start + "/" + end);
  json.key("position").begin_object();
  json.key("epoch").value(epoch);
  json.key("referenceFrame").value("FIXED");
  json.key("cartographicDegrees").begin_array();
  for (const TrackStage& stage : stages) {
    for (const TrackPoint& p : stage.points) {
      json.value(p.time_s).value(p.longitude_deg).value(p.latitude_deg).value(p.height_m);
    }
  }
  json.end_array();
  json.end_object();
  json.key("point").begin_object();
  json.key("pixelSize").value(8);
  json.end_object();
  json.key("path").begin_object();
  json.key("width").value(2);
  json.key("leadTime").value(0);
  json.key("trailTime").value(std::ceil(last_s - first_s) + 1.0);  // the whole flight stays drawn
  json.key("resolution").value(1);
  json.key("material").begin_object();
  json.key("solidColor").begin_object();
  json.key("color").begin_object();
  json.key("rgba").begin_array().value(255).value(200).value(0).value(255).end_array();
  json.end_object();
  json.end_object();
  json.end_object();
  json.end_object();
  json.end_object();
  json.end_array();
  return json.str();
}

}  // namespace ascent::report

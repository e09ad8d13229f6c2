#include "cli/help_footer.h"

namespace ascent {

std::string top_level_help_footer() {
  return "Examples:\n"
         "  ascent solve missions/rally6/problem-1.yaml --set burn1.tilt.start=\"12 s\" --format json\n"
         "  ascent sweep missions/rally6/problem-1.yaml --vary burn1.duration=116s:120s:1s --out sweep.csv\n"
         "  ascent stats sweep.csv --column final_altitude_km\n"
         "  ascent check missions --junit check.xml\n"
         "  ascent solve missions/rotating-earth/cape-canaveral-due-east.yaml --out out/due-east\n"
         "  ascent export out/due-east --format kml --out due-east.kml\n"
         "  ascent COMMAND --help\n"
         "\n"
         "Exit status:\n"
         "  0    success (check: every file passed; sweep: every case ok)\n"
         "  1    the mission ran but failed: a target did not converge, the flight failed, check found\n"
         "       a mismatch, or a sweep case failed\n"
         "  2    invalid input: bad usage, a file that cannot be read or is invalid; nothing is written\n"
         "  130  interrupted (SIGINT or SIGTERM)\n";
}

}  // namespace ascent

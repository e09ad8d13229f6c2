#include "loader/set_of_varied.h"

#include <fmt/format.h>

#include "loader/block_reader.h"

namespace ascent::loader {

void reject_set_of_varied(const MissionSettings& settings, const Checked& mission, const Overrides& overrides) {
  const Checked* targets = mission.member("targets");
  for (std::size_t k = 0; k < settings.targets.size(); ++k) {
    const TargetSettings& t = settings.targets[k];
    for (const TargetVariable& v : t.vary) {
      if (!overrides.took(v.path)) continue;
      // Pointed at the target's `vary`, not at the --set: the target is what overwrites the value.
      const Checked& vary = *targets->items.at(k).member("vary");
      const std::string target = fmt::format("targets.{}", k + 1);
      const char* start_key = t.method == TargetMethod::secant ? "guesses" : "start";
      fail_semantic(vary,
                    fmt::format("{}, which --set {} also sets: {} solves for it, so the set value would be overwritten",
                                v.path, v.path, target),
                    fmt::format("a --set of a value no target varies (to start {} elsewhere, --set {}.{})", target,
                                target, start_key));
    }
  }
  if (!settings.optimize) return;
  const Checked& vary = *mission.member("optimize")->member("vary");
  for (std::size_t j = 0; j < settings.optimize->vary.size(); ++j) {
    const std::string& path = settings.optimize->vary[j].path;
    if (!overrides.took(path)) continue;
    // At the variable's path, as for a target: the optimiser is what overwrites the value.
    fail_semantic(*vary.items.at(j).member("path"),
                  fmt::format("{}, which --set {} also sets: optimize varies it, so the set value would be "
                              "overwritten",
                              path, path),
                  fmt::format("a --set of a value optimize does not vary (to start it elsewhere, --set "
                              "optimize.vary.{}.start)",
                              j + 1));
  }
}

}  // namespace ascent::loader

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
}

}  // namespace ascent::loader

#include "physics/aerodynamics.h"

namespace ascent {

std::vector<double> aerodynamic_branch_mach(const EnvironmentSettings& environment) {
  std::vector<double> mach;
  switch (environment.aerodynamics) {
    case AerodynamicsModel::rally6:
      mach = {rally6::kLowerBranchMach, rally6::kUpperBranchMach, rally6::kLiftBranchMach};
      break;
    case AerodynamicsModel::table:
      for (const AeroTableRow& row : environment.aerodynamics_table->rows) mach.push_back(row.mach);
      break;
    case AerodynamicsModel::none:
    case AerodynamicsModel::constant: break;
  }
  return mach;
}

}  // namespace ascent

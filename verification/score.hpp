#pragma once
// `verify score`: snapshots a user already has (from any code, in the SWIFT / GADGET-HDF5
// layout) scored against a case's reference exactly as its runs are: the same norms, fits,
// expectations, results files and report. Each snapshot is a sweep point of the method
// `label` (registered like an outside code: no axes) at its resolution, and the sweep's
// scheme reads it instead of running anything.
#include <filesystem>
#include <string>
#include <vector>

#include "verification/verify.hpp"

namespace hydro::verification {

/// The resolution of the case's particle IC with `particles` particles: the n whose
/// ic::from_scene count it is (near the count's D-th-root scaling from n = 64). Error naming
/// `file` when none has that count (give the resolution instead).
int resolution_of(const Case& c, std::size_t particles, const std::string& file);

/// Scores `snapshots` (resolutions[i] the i-th's, or inferred when `resolutions` is empty)
/// as runs of method `label` of case `c`, into options.out / c.name like verify_case.
VerifyOutcome score_snapshots(const Case& c, const std::vector<std::filesystem::path>& snapshots,
                              std::vector<int> resolutions, const std::string& label,
                              VerifyOptions options, std::ostream& log);

}  // namespace hydro::verification

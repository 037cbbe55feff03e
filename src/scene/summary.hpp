#pragma once
#include <filesystem>

#include "scene/scene.hpp"
#include "time/run_summary.hpp"

namespace poroheart {

// summary.json: what was built and what the run did (written to a temporary name, renamed).
void write_summary(const std::filesystem::path& file, const Scene& scene, const RunSummary& s,
                   const std::vector<int>& probe_widths);

}  // namespace poroheart

#include "sample.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "actpoly/scenario/stance_dataset.h"
#include "progress.h"

namespace actpoly::cli {

int RunSample(const SampleRequest& request, std::ostream& out) {
  SampleSpec spec = LoadSampleSpec(request.spec);
  if (request.count) spec.count = *request.count;
  if (request.seed) spec.distribution.seed = *request.seed;
  if (spec.count == 0) throw std::invalid_argument(request.spec + ": count: no stances to sample (give --count)");
  if (request.threads < 1)
    throw std::invalid_argument("--threads " + std::to_string(request.threads) + ": must be >= 1");
  BatchOptions batch;
  batch.threads = request.threads;
  batch.progress = ProgressLine(request.quiet, request.progress, "stances");
  const auto start = std::chrono::steady_clock::now();
  const LabelledStances labelled = LabelSampledStances(spec, request.first, spec.count, batch);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteStanceDataset(request.output, spec, labelled);
  const auto feasible = std::count_if(labelled.verdicts.begin(), labelled.verdicts.end(),
                                      [](const SampleVerdict& v) { return v.feasible; });
  out << labelled.stances.size() << " stances (" << request.first << " … " << request.first + spec.count - 1
      << ", seed " << spec.distribution.seed << "): " << feasible << " feasible, labelled in " << seconds << " s ("
      << static_cast<double>(spec.count) / seconds << " stances/s on " << request.threads << " thread"
      << (request.threads == 1 ? "" : "s") << "), written to " << request.output << "\n";
  return 0;
}

}  // namespace actpoly::cli

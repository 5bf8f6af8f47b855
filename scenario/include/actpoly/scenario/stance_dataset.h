#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "actpoly/batch/stance_batch.h"
#include "actpoly/scenario/sample_spec.h"

namespace actpoly {

/** Stances first … first + n − 1 of a spec's distribution and their verdicts. */
struct LabelledStances {
  std::uint64_t first = 0;
  std::vector<StanceCase> stances;
  std::vector<SampleVerdict> verdicts;
};

/** Samples stances [first, first + count) of `spec` and labels them
 * (LabelStances, split by `batch`): the same bits for any split. */
LabelledStances LabelSampledStances(const SampleSpec& spec, std::uint64_t first, std::uint64_t count,
                                    const BatchOptions& batch = {});

/** `labelled` as columns, one row per stance, row-major (what the HDF5
 * file holds): NaN where a value is missing (a leg that could not be set
 * up, an exact margin not asked for). */
struct StanceTable {
  std::size_t rows = 0, legs = 0;
  std::vector<std::string> leg_names;
  std::vector<std::uint64_t> index;
  std::vector<double> feet;  ///< rows × legs × 3
  std::vector<double> com;   ///< rows × 3
  std::vector<double> roll, pitch, mu, torque_scale, margin, exact_margin;
  std::vector<std::int8_t> feasible;
  std::vector<double> max_normal_force;  ///< rows × legs
  std::vector<std::string> binding, reason;
};
StanceTable Tabulate(const SampleSpec& spec, const LabelledStances& labelled);

/**
 * Writes `labelled` as an HDF5 file (docs/scale.md): one row per stance —
 * index, feet (n × legs × 3), com, roll, pitch, mu, torque_scale, feasible,
 * margin, binding, reason, max_normal_force (n × legs), and exact_margin
 * when the spec asks for it — with the spec (every default written out),
 * first, count, seed and legs as attributes. The file appears whole or not
 * at all: it is written under a temporary name and renamed.
 * @throws std::invalid_argument when the file cannot be written (naming it).
 */
void WriteStanceDataset(const std::string& path, const SampleSpec& spec, const LabelledStances& labelled);

}  // namespace actpoly

// Many stances at once on every core, sampled datasets.

#include <algorithm>
#include <filesystem>
#include <limits>

#include "actpoly/batch/stance_batch.h"
#include "actpoly/scenario/sample_spec.h"
#include "actpoly/scenario/stance_dataset.h"
#include "bindings.h"

namespace actpoly::python {
namespace {

/** label_stances' answer, arrays over the stances. */
struct StanceLabels {
  std::vector<bool> feasible;
  Eigen::VectorXd margin, exact_margin;
  Eigen::MatrixXd max_normal_force;  // n × legs
  std::vector<std::string> binding, reason;
};

StanceLabels Labels(const std::vector<SampleVerdict>& verdicts, std::size_t legs) {
  const auto n = static_cast<Eigen::Index>(verdicts.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  StanceLabels out{{},
                   Eigen::VectorXd(n),
                   Eigen::VectorXd::Constant(n, nan),
                   Eigen::MatrixXd::Constant(n, static_cast<Eigen::Index>(legs), nan),
                   {},
                   {}};
  for (Eigen::Index k = 0; k < n; ++k) {
    const SampleVerdict& v = verdicts[static_cast<std::size_t>(k)];
    out.feasible.push_back(v.feasible);
    out.margin[k] = v.margin;
    if (v.exact_margin) out.exact_margin[k] = *v.exact_margin;
    for (std::size_t l = 0; l < v.max_normal_force.size() && l < legs; ++l) {
      out.max_normal_force(k, static_cast<Eigen::Index>(l)) = v.max_normal_force[l];
    }
    out.binding.push_back(v.binding);
    out.reason.push_back(v.reason);
  }
  return out;
}

void BindLabels(py::module_& m) {
  py::class_<StanceLabels>(m, "StanceLabels", "What `label_stances` says of each stance, as arrays.")
      .def_property_readonly(
          "feasible", [](const StanceLabels& l) { return BoolArray(l.feasible); }, "(n,) bool array")
      .def_readonly("margin", &StanceLabels::margin, "(n,) array: the lifted LP's margin, N")
      .def_readonly("exact_margin", &StanceLabels::exact_margin,
                    "(n,) array: the FWP's margin, N (NaN unless asked for, or where the FWP failed)")
      .def_readonly("max_normal_force", &StanceLabels::max_normal_force,
                    "(n, legs) array: each foot's largest normal force within its limits, N (NaN if not set up)")
      .def_readonly("binding", &StanceLabels::binding, "list of str: the binding limit of each stance")
      .def_readonly("reason", &StanceLabels::reason, "list of str: why each infeasible stance is (empty otherwise)")
      .def("__repr__", [](const StanceLabels& l) {
        return "StanceLabels(stances=" + std::to_string(l.feasible.size()) +
               ", feasible=" + std::to_string(std::count(l.feasible.begin(), l.feasible.end(), true)) + ")";
      });
}

/** A sampling spec from a path or a dict (the JSON of docs/scale.md). */
SampleSpec SpecArgument(const py::object& spec) {
  if (py::isinstance<py::str>(spec) || py::isinstance(spec, py::module_::import("os").attr("PathLike"))) {
    return LoadSampleSpec(py::cast<std::string>(py::str(spec)));
  }
  if (!py::isinstance<py::dict>(spec)) {
    throw py::type_error("spec must be a path or a dict, got " +
                         std::string(py::str(py::type::of(spec).attr("__name__"))));
  }
  const auto text = py::cast<std::string>(py::module_::import("json").attr("dumps")(spec));
  return ParseSampleSpec(text, "spec", std::filesystem::current_path().string());
}

/** `values` (one per stance) or one value for all. */
std::vector<double> PerStance(const py::object& values, std::size_t n, const char* name) {
  if (py::isinstance<py::float_>(values) || py::isinstance<py::int_>(values)) {
    return std::vector<double>(n, py::cast<double>(values));
  }
  const auto list = py::cast<std::vector<double>>(values);
  if (list.size() != n) {
    throw std::invalid_argument(std::string(name) + " must be a number or have n = " + std::to_string(n) +
                                " entries, got " + std::to_string(list.size()));
  }
  return list;
}

py::dict TableDict(const StanceTable& t, const SampleSpec& spec) {
  const auto rows = static_cast<py::ssize_t>(t.rows), legs = static_cast<py::ssize_t>(t.legs);
  const auto array = [](const std::vector<double>& v, std::vector<py::ssize_t> shape) {
    return py::array_t<double>(shape, v.data());
  };
  py::dict out("index"_a = py::array_t<std::uint64_t>({rows}, t.index.data()),
               "feet"_a = array(t.feet, {rows, legs, 3}), "com"_a = array(t.com, {rows, 3}),
               "roll"_a = array(t.roll, {rows}), "pitch"_a = array(t.pitch, {rows}), "mu"_a = array(t.mu, {rows}),
               "torque_scale"_a = array(t.torque_scale, {rows}),
               "feasible"_a = py::array_t<std::int8_t>({rows}, t.feasible.data()).attr("astype")("bool"),
               "margin"_a = array(t.margin, {rows}), "max_normal_force"_a = array(t.max_normal_force, {rows, legs}),
               "binding"_a = t.binding, "reason"_a = t.reason, "legs"_a = t.leg_names, "spec"_a = SampleSpecJson(spec));
  if (spec.options.exact_margin) out["exact_margin"] = array(t.exact_margin, {rows});
  return out;
}

LabelledStances Label(const SampleSpec& spec, std::uint64_t first, std::uint64_t count, int threads) {
  BatchOptions batch;
  batch.threads = threads;
  const py::gil_scoped_release release;
  return LabelSampledStances(spec, first, count, batch);
}

constexpr const char* kSpecParameters = R"doc(spec : str or dict
    The sampling spec (docs/scale.md): a JSON file's path, or its dict.
first : int, default 0
    Index of the first stance (a shard's start).
count : int, optional
    How many stances (default: the spec's count).
threads : int, default 1
    Threads to label on; the result is the same for any.)doc";

}  // namespace

void BindBatch(py::module_& m) {
  BindLabels(m);
  m.def(
      "sample_stances",
      [](const py::object& spec_argument, std::uint64_t first, std::optional<std::uint64_t> count, int threads) {
        const SampleSpec spec = SpecArgument(spec_argument);
        const LabelledStances labelled = Label(spec, first, count.value_or(spec.count), threads);
        return TableDict(Tabulate(spec, labelled), spec);
      },
      "spec"_a, "first"_a = 0, "count"_a = py::none(), "threads"_a = 1,
      (std::string(R"doc(Stances drawn from a spec's distribution, labelled (the GIL released meanwhile).

Stance i is the same on any machine, thread count or shard (a counter-based
generator keyed by its index).

Parameters
----------
)doc") +
       kSpecParameters + R"doc(

Returns
-------
dict
    The columns of `actpoly sample`'s HDF5 file, one row per stance: index,
    feet (n, legs, 3), com (n, 3), roll, pitch, mu, torque_scale, feasible
    (bool), margin (N), max_normal_force (n, legs), binding, reason (lists
    of str), exact_margin when the spec asks; legs and spec (JSON text).
)doc")
          .c_str());
  m.def(
      "write_stance_dataset",
      [](const std::string& path, const py::object& spec_argument, std::uint64_t first,
         std::optional<std::uint64_t> count, int threads) {
        const SampleSpec spec = SpecArgument(spec_argument);
        const LabelledStances labelled = Label(spec, first, count.value_or(spec.count), threads);
        const py::gil_scoped_release release;
        WriteStanceDataset(path, spec, labelled);
      },
      "path"_a, "spec"_a, "first"_a = 0, "count"_a = py::none(), "threads"_a = 1,
      (std::string(R"doc(Samples and labels stances and writes them as HDF5, as `actpoly sample` does.

The file appears whole or not at all (written under a temporary name, then
renamed); read it with h5py (docs/scale.md).

Parameters
----------
path : str
    The HDF5 file to write.
)doc") +
       kSpecParameters + R"doc(

Returns
-------
None
)doc")
          .c_str());
  m.def(
      "label_stances",
      [](const Robot& robot, const py::object& feet, const Eigen::MatrixXd& com_points, double mass,
         const py::object& roll, const py::object& pitch, const py::object& mu, const py::object& torque_scale,
         const FrictionCone& friction, bool include_leg_gravity, bool exact_margin, int threads) {
        const Eigen::MatrixXd com = ColumnsArgument(com_points, 3, "com");
        const auto n = static_cast<std::size_t>(com.cols());
        std::vector<StanceCase> stances(n);
        const std::vector<double> rolls = PerStance(roll, n, "roll"), pitches = PerStance(pitch, n, "pitch"),
                                  mus = PerStance(mu, n, "mu"), scales = PerStance(torque_scale, n, "torque_scale");
        for (const auto& [leg, points] : py::cast<std::map<std::string, Eigen::MatrixXd>>(feet)) {
          const Eigen::MatrixXd p = ColumnsArgument(points, 3, "feet['" + leg + "']");
          if (static_cast<std::size_t>(p.cols()) != n) {
            throw std::invalid_argument("feet['" + leg + "'] must have n = " + std::to_string(n) + " positions");
          }
          for (std::size_t k = 0; k < n; ++k) stances[k].feet.emplace_back(leg, p.col(static_cast<Eigen::Index>(k)));
        }
        for (std::size_t k = 0; k < n; ++k) {
          stances[k].p_WCoM = com.col(static_cast<Eigen::Index>(k));
          stances[k].R_WB = Eigen::AngleAxisd(pitches[k], Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rolls[k], Eigen::Vector3d::UnitX());
          stances[k].mu = mus[k];
          stances[k].torque_scale = scales[k];
        }
        StanceCheckOptions options;
        options.mass = mass;
        options.friction = friction;
        options.include_leg_gravity = include_leg_gravity;
        options.exact_margin = exact_margin;
        BatchOptions batch;
        batch.threads = threads;
        std::vector<SampleVerdict> verdicts;
        {
          const py::gil_scoped_release release;
          verdicts = LabelStances(robot, stances, options, batch);
        }
        return Labels(verdicts, stances.empty() ? 0 : stances.front().feet.size());
      },
      "robot"_a, "feet"_a, "com"_a, "mass"_a, "roll"_a = 0.0, "pitch"_a = 0.0, "mu"_a = 0.8, "torque_scale"_a = 1.0,
      "friction"_a = FrictionCone{}, "include_leg_gravity"_a = true, "exact_margin"_a = false, "threads"_a = 1,
      Doc(R"doc(Many stances labelled at once on `threads` threads (the GIL released meanwhile).

The base at the origin, rolled and pitched; each stance independent, so the
answers are the same for any thread count.

Parameters
----------
{robot}
feet : dict
    {leg: (3, n) array} world foot positions per stance, m.
com : (3, n) array
    The CoM per stance, m.
{mass}
roll, pitch : float or (n,) array, default 0
    The base's roll and pitch, rad.
mu : float or (n,) array, default 0.8
    Friction coefficient of every foot.
torque_scale : float or (n,) array, default 1
    Factor on every joint-torque limit.
friction : FrictionCone, default FrictionCone()
    The pyramid's faces and approximation (its mu is replaced by `mu`).
{include_leg_gravity}
exact_margin : bool, default False
    Whether the FWP's exact margin is computed too (slower).
threads : int, default 1
    Threads to label on.

Returns
-------
StanceLabels
    feasible, margin (N, the lifted LP's), exact_margin, max_normal_force
    (n, legs, in the order of `feet`), binding and reason per stance.
)doc")
          .c_str());
}

}  // namespace actpoly::python

#include "actpoly/scenario/stance_dataset.h"

#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace actpoly {
namespace {

// An HDF5 identifier closed by its own function when it goes.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw std::invalid_argument("HDF5: could not create " + what);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { close_(id_); }
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

class DatasetFile {
 public:
  explicit DatasetFile(const std::string& path)
      : file_(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "'" + path + "'") {}

  // A dataset of `dims` from row-major `data` of HDF5 type `type`.
  void Write(const std::string& name, hid_t type, const std::vector<hsize_t>& dims, const void* data) {
    const Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose, name);
    const Handle set(H5Dcreate2(file_.get(), name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     H5Dclose, name);
    if (dims[0] > 0 && H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
      throw std::invalid_argument("HDF5: could not write " + name);
    }
  }
  void Strings(const std::string& name, const std::vector<std::string>& values) {
    std::vector<const char*> pointers;
    for (const std::string& v : values) pointers.push_back(v.c_str());
    const Handle type(StringType(), H5Tclose, "a string type");
    Write(name, type.get(), {values.size()}, pointers.data());
  }
  void Bools(const std::string& name, const std::vector<std::int8_t>& values) {
    // h5py's bool: an int8 enum of FALSE = 0 and TRUE = 1.
    const Handle type(H5Tenum_create(H5T_NATIVE_INT8), H5Tclose, "a bool type");
    const std::int8_t no = 0, yes = 1;
    H5Tenum_insert(type.get(), "FALSE", &no);
    H5Tenum_insert(type.get(), "TRUE", &yes);
    Write(name, type.get(), {values.size()}, values.data());
  }
  void Attribute(const std::string& name, const std::string& value) {
    const Handle type(StringType(), H5Tclose, "a string type");
    const Handle space(H5Screate(H5S_SCALAR), H5Sclose, name);
    const Handle attribute(H5Acreate2(file_.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                           H5Aclose, name);
    const char* text = value.c_str();
    if (H5Awrite(attribute.get(), type.get(), &text) < 0) throw std::invalid_argument("HDF5: could not write " + name);
  }
  void Attribute(const std::string& name, std::uint64_t value) {
    const Handle space(H5Screate(H5S_SCALAR), H5Sclose, name);
    const Handle attribute(
        H5Acreate2(file_.get(), name.c_str(), H5T_NATIVE_UINT64, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
        name);
    if (H5Awrite(attribute.get(), H5T_NATIVE_UINT64, &value) < 0) {
      throw std::invalid_argument("HDF5: could not write " + name);
    }
  }

 private:
  static hid_t StringType() {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    return type;
  }
  Handle file_;
};

void WriteRows(DatasetFile& file, const SampleSpec& spec, const StanceTable& t) {
  const std::size_t n = t.rows, legs = t.legs;
  file.Write("index", H5T_NATIVE_UINT64, {n}, t.index.data());
  file.Write("feet", H5T_NATIVE_DOUBLE, {n, legs, 3}, t.feet.data());
  file.Write("com", H5T_NATIVE_DOUBLE, {n, 3}, t.com.data());
  file.Write("roll", H5T_NATIVE_DOUBLE, {n}, t.roll.data());
  file.Write("pitch", H5T_NATIVE_DOUBLE, {n}, t.pitch.data());
  file.Write("mu", H5T_NATIVE_DOUBLE, {n}, t.mu.data());
  file.Write("torque_scale", H5T_NATIVE_DOUBLE, {n}, t.torque_scale.data());
  file.Bools("feasible", t.feasible);
  file.Write("margin", H5T_NATIVE_DOUBLE, {n}, t.margin.data());
  if (spec.options.exact_margin) file.Write("exact_margin", H5T_NATIVE_DOUBLE, {n}, t.exact_margin.data());
  file.Write("max_normal_force", H5T_NATIVE_DOUBLE, {n, legs}, t.max_normal_force.data());
  file.Strings("binding", t.binding);
  file.Strings("reason", t.reason);
}

}  // namespace

LabelledStances LabelSampledStances(const SampleSpec& spec, std::uint64_t first, std::uint64_t count,
                                    const BatchOptions& batch) {
  LabelledStances out;
  out.first = first;
  out.stances.reserve(count);
  for (std::uint64_t i = first; i < first + count; ++i) out.stances.push_back(SampleStance(spec.distribution, i));
  out.verdicts = LabelStances(*spec.robot, out.stances, spec.options, batch);
  return out;
}

StanceTable Tabulate(const SampleSpec& spec, const LabelledStances& labelled) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  StanceTable t;
  const std::size_t n = t.rows = labelled.stances.size(), legs = t.legs = spec.distribution.nominal_feet.size();
  for (const auto& [leg, p] : spec.distribution.nominal_feet) t.leg_names.push_back(leg);
  t.max_normal_force.assign(n * legs, nan);
  for (std::size_t k = 0; k < n; ++k) {
    const StanceCase& s = labelled.stances[k];
    const SampleVerdict& v = labelled.verdicts[k];
    t.index.push_back(labelled.first + k);
    for (std::size_t l = 0; l < legs; ++l) {
      for (int a = 0; a < 3; ++a) t.feet.push_back(s.feet[l].second[a]);
    }
    for (int a = 0; a < 3; ++a) t.com.push_back(s.p_WCoM[a]);
    const Eigen::Matrix3d R = s.R_WB.toRotationMatrix();  // Ry(pitch) Rx(roll)
    t.roll.push_back(std::atan2(R(2, 1), R(2, 2)));
    t.pitch.push_back(std::asin(-R(2, 0)));
    t.mu.push_back(s.mu);
    t.torque_scale.push_back(s.torque_scale);
    t.feasible.push_back(v.feasible ? 1 : 0);
    t.margin.push_back(v.margin);
    t.exact_margin.push_back(v.exact_margin.value_or(nan));
    for (std::size_t l = 0; l < v.max_normal_force.size() && l < legs; ++l) {
      t.max_normal_force[k * legs + l] = v.max_normal_force[l];
    }
    t.binding.push_back(v.binding);
    t.reason.push_back(v.reason);
  }
  return t;
}

void WriteStanceDataset(const std::string& path, const SampleSpec& spec, const LabelledStances& labelled) {
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(parent)) {
    throw std::invalid_argument("could not write '" + path + "': no directory " + parent.string());
  }
  const std::string temporary = path + ".part-" + std::to_string(::getpid());
  try {
    DatasetFile file(temporary);
    const StanceTable table = Tabulate(spec, labelled);
    WriteRows(file, spec, table);
    std::string legs;
    for (const std::string& leg : table.leg_names) legs.append(legs.empty() ? "" : ",").append(leg);
    file.Attribute("format", "actpoly stance dataset 1");
    file.Attribute("spec", SampleSpecJson(spec));
    file.Attribute("legs", legs);
    file.Attribute("first", labelled.first);
    file.Attribute("count", static_cast<std::uint64_t>(labelled.stances.size()));
    file.Attribute("seed", spec.distribution.seed);
  } catch (...) {
    std::filesystem::remove(temporary);
    throw;
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary);
    throw std::invalid_argument("could not write '" + path + "': " + error.message());
  }
}

}  // namespace actpoly

#pragma once

// Reading a scenario's JSON: a value with its path in the document, for
// messages that name the file, the path and the value.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace actpoly::internal {

using Json = nlohmann::ordered_json;  // keeps the file's order (of the feet, say)

// A JSON value with its path in the document, for messages that name both.
class Node {
 public:
  Node(const Json& value, std::string path, const std::string& source)
      : value_(&value), path_(std::move(path)), source_(&source) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw std::invalid_argument(*source_ + ": " + (path_.empty() ? "the document" : path_) + ": " + what);
  }

  bool Has(const std::string& key) const { return value_->contains(key); }

  Node operator[](const std::string& key) const {
    Require(key);
    return Node(value_->at(key), Join(key), *source_);
  }

  // Fails when `key` is missing, saying why it is required.
  void Require(const std::string& key, const std::string& why = "required") const {
    if (!Has(key)) Node(*value_, Join(key), *source_).Fail("missing (" + why + ")");
  }

  std::optional<Node> Find(const char* key) const {
    if (!Has(key)) return std::nullopt;
    return Node(value_->at(key), Join(key), *source_);
  }

  // An object with no keys outside `known`.
  void ExpectObject(std::initializer_list<const char*> known) const {
    if (!value_->is_object()) Fail("must be an object");
    for (const auto& [key, value] : value_->items()) {
      bool listed = false;
      for (const char* k : known) listed = listed || key == k;
      if (!listed) {
        std::string names;
        for (const char* k : known) names += (names.empty() ? "" : ", ") + std::string(k);
        Node(value, Join(key), *source_).Fail("unknown key (known here: " + names + ")");
      }
    }
  }

  bool IsObject() const { return value_->is_object(); }
  bool IsBool() const { return value_->is_boolean(); }
  bool IsArray() const { return value_->is_array(); }

  double Number() const {
    if (!value_->is_number()) Fail("must be a number, got " + value_->dump());
    const double x = value_->get<double>();
    if (!std::isfinite(x)) Fail("must be finite");
    return x;
  }
  double Positive() const {
    const double x = Number();
    if (!(x > 0.0)) Fail("must be > 0, got " + value_->dump());
    return x;
  }
  // An integer in [minimum, maximum], compared before any narrowing.
  int Integer(int minimum, int maximum) const {
    if (!value_->is_number_integer()) Fail("must be an integer, got " + value_->dump());
    // Compared as a signed 64-bit integer, unless above its range.
    const bool huge =
        value_->is_number_unsigned() && value_->get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX);
    const bool in_range = !huge && value_->get<std::int64_t>() >= minimum && value_->get<std::int64_t>() <= maximum;
    if (!in_range) {
      Fail("must be in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "], got " + value_->dump());
    }
    return value_->get<int>();
  }
  bool Bool() const {
    if (!value_->is_boolean()) Fail("must be true or false, got " + value_->dump());
    return value_->get<bool>();
  }
  std::string String() const {
    if (!value_->is_string()) Fail("must be a string, got " + value_->dump());
    return value_->get<std::string>();
  }

  std::vector<Node> Items() const {
    if (!value_->is_array()) Fail("must be a list");
    std::vector<Node> items;
    for (std::size_t i = 0; i < value_->size(); ++i) {
      items.emplace_back((*value_)[i], path_ + "[" + std::to_string(i) + "]", *source_);
    }
    return items;
  }

  // A list of `size` finite numbers (any length ≥ 1 when size < 0).
  Eigen::VectorXd Vector(int size = -1) const {
    const std::vector<Node> items = Items();
    if (size >= 0 && static_cast<int>(items.size()) != size) {
      Fail("must have " + std::to_string(size) + " entries, got " + std::to_string(items.size()));
    }
    if (items.empty()) Fail("must not be empty");
    Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
    for (std::size_t i = 0; i < items.size(); ++i) v[static_cast<Eigen::Index>(i)] = items[i].Number();
    return v;
  }

  // A list of `rows` rows of equal length.
  Eigen::MatrixXd Matrix(int rows) const {
    const std::vector<Node> items = Items();
    if (static_cast<int>(items.size()) != rows) {
      Fail("must have " + std::to_string(rows) + " rows, got " + std::to_string(items.size()));
    }
    const Eigen::VectorXd first = items[0].Vector();
    Eigen::MatrixXd M(rows, first.size());
    for (int r = 0; r < rows; ++r) M.row(r) = items[r].Vector(static_cast<int>(first.size())).transpose();
    return M;
  }

  const std::string& path() const { return path_; }
  const Json& json() const { return *value_; }

 private:
  std::string Join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  const Json* value_;
  std::string path_;
  const std::string* source_;
};

}  // namespace actpoly::internal

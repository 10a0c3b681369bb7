#pragma once
/// Reading values out of an object file's JSON, naming the field of every problem. Internal to
/// sim/objects: the reading of the file, and the success check evaluated at run time.
#include "core/common/Error.h"
#include "sim/objects/Expression.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>
#include <utility>

namespace adarpg::sim {

using Json = nlohmann::ordered_json;

class ObjectReader {
public:
  ObjectReader(std::string source, ExpressionContext& ctx) : source_(std::move(source)), ctx_(ctx) {}

  /// Throws adarpg::Error("object", "<source>: <field>: <why>").
  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw Error("object", source_ + ": " + field + ": " + why);
  }
  /// A number, or an expression string evaluated now.
  double num(const Json& j, const std::string& field) const {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
      try {
        return ctx_.eval(j.get<std::string>());
      } catch (const Error& e) {
        fail(field, e.what());
      }
    }
    fail(field, "expected a number or an expression string");
  }
  double num(const Json& obj, const char* key, const std::string& field, double fallback) const {
    return obj.contains(key) ? num(obj[key], field + "." + key) : fallback;
  }
  Eigen::Vector3d vec3(const Json& obj, const char* key, const std::string& field,
                       const Eigen::Vector3d& fallback) const {
    if (!obj.contains(key)) return fallback;
    const Json& a = obj[key];
    if (!a.is_array() || a.size() != 3) fail(field + "." + key, "expected an array of three values");
    return {num(a[0], field + "." + key + "[0]"), num(a[1], field + "." + key + "[1]"),
            num(a[2], field + "." + key + "[2]")};
  }
  std::string str(const Json& obj, const char* key, const std::string& field) const {
    if (!obj.contains(key) || !obj[key].is_string()) fail(field + "." + key, "expected a string");
    return obj[key].get<std::string>();
  }
  std::string str(const Json& obj, const char* key, const std::string& field, const std::string& fallback) const {
    return obj.contains(key) ? str(obj, key, field) : fallback;
  }
  /// Evaluates a condition at run time; throws adarpg::Error when the expression is broken.
  bool holds(const std::string& expr) const { return ctx_.eval(expr) != 0; }

  const std::string& source() const { return source_; }
  ExpressionContext& context() const { return ctx_; }

private:
  std::string source_;
  ExpressionContext& ctx_;
};

} // namespace adarpg::sim

#pragma once
/// Arithmetic expressions of the object files: numbers, parameter names, + - * / ^, unary
/// minus, parentheses, pi, the functions sin cos tan sqrt abs min max floor, and comparisons
/// (< <= > >= == !=) and logic (&& || !) that give 1 or 0. Parameter
/// expressions may also draw from the seeded generator with uniform(a, b) and pick(n)
/// (an integer in [0, n)).
#include <functional>
#include <map>
#include <random>
#include <string>
#include <cstdint>

namespace adarpg::sim {

class ExpressionContext {
public:
  explicit ExpressionContext(std::uint64_t seed) : rng_(seed) {}
  /// Evaluates `text`; throws adarpg::Error("object", ...) naming the problem.
  double eval(const std::string& text);
  void set(const std::string& name, double value) { vars_[name] = value; }
  bool has(const std::string& name) const { return vars_.count(name) > 0; }
  double get(const std::string& name) const { return vars_.at(name); }
  const std::map<std::string, double>& variables() const { return vars_; }

private:
  friend class ExpressionParser;
  std::map<std::string, double> vars_;
  std::mt19937_64 rng_;
};

} // namespace adarpg::sim

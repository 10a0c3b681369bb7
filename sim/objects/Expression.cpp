#include "sim/objects/Expression.h"
#include "core/common/Error.h"

#include <cctype>
#include <cmath>
#include <vector>

namespace adarpg::sim {

/// Recursive-descent parser evaluating as it reads.
class ExpressionParser {
public:
  ExpressionParser(const std::string& t, ExpressionContext& c) : text_(t), ctx_(c) {}

  double parse() {
    const double v = logicalOr();
    skipSpace();
    if (pos_ != text_.size()) fail("unexpected '" + text_.substr(pos_, 1) + "'");
    if (!std::isfinite(v)) fail("the value is not a finite number");
    return v;
  }

private:
  [[noreturn]] void fail(const std::string& why) const {
    const std::string shown = text_.size() > 80 ? text_.substr(0, 80) + "..." : text_;
    throw Error("object", "in expression \"" + shown + "\": " + why);
  }
  /// One level of the recursion (brackets, signs, powers): a hostile file's nesting ends in an
  /// error, not in the end of the stack.
  class Nested {
  public:
    explicit Nested(ExpressionParser& p) : p_(p) {
      if (++p_.depth_ > kMaxDepth) p_.fail("nested more than " + std::to_string(kMaxDepth) + " deep");
    }
    ~Nested() { --p_.depth_; }
    Nested(const Nested&) = delete;
    Nested& operator=(const Nested&) = delete;

  private:
    ExpressionParser& p_;
  };
  static constexpr int kMaxDepth = 200;
  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  // Comparisons and logic give 1 or 0, so mechanism rules and success checks are expressions too.
  double logicalOr() {
    double v = logicalAnd();
    while (accept2("||")) {
      const double r = logicalAnd();
      v = (v != 0 || r != 0) ? 1 : 0;
    }
    return v;
  }
  double logicalAnd() {
    double v = comparison();
    while (accept2("&&")) {
      const double r = comparison();
      v = (v != 0 && r != 0) ? 1 : 0;
    }
    return v;
  }
  double comparison() {
    double v = sum();
    for (;;) {
      if (accept2("<="))
        v = v <= sum() ? 1 : 0;
      else if (accept2(">="))
        v = v >= sum() ? 1 : 0;
      else if (accept2("=="))
        v = v == sum() ? 1 : 0;
      else if (accept2("!="))
        v = v != sum() ? 1 : 0;
      else if (accept('<'))
        v = v < sum() ? 1 : 0;
      else if (accept('>'))
        v = v > sum() ? 1 : 0;
      else
        return v;
    }
  }
  bool accept2(const char* op) {
    skipSpace();
    if (text_.compare(pos_, 2, op) == 0) {
      pos_ += 2;
      return true;
    }
    return false;
  }
  double sum() {
    double v = product();
    for (;;) {
      if (accept('+'))
        v += product();
      else if (accept('-'))
        v -= product();
      else
        return v;
    }
  }
  double product() {
    double v = power();
    for (;;) {
      if (accept('*'))
        v *= power();
      else if (accept('/')) {
        const double d = power();
        if (d == 0) fail("division by zero");
        v /= d;
      } else
        return v;
    }
  }
  double power() {
    const Nested level(*this);
    const double b = unary();
    if (accept('^')) return std::pow(b, power());
    return b;
  }
  double unary() {
    const Nested level(*this);
    if (accept('-')) return -unary();
    if (text_.compare(pos_ < text_.size() ? pos_ : text_.size(), 2, "!=") != 0 && accept('!'))
      return unary() == 0 ? 1 : 0;
    if (accept('+')) return unary();
    return atom();
  }
  double atom() {
    skipSpace();
    if (accept('(')) {
      const double v = logicalOr();
      if (!accept(')')) fail("missing ')'");
      return v;
    }
    if (pos_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.')) {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(text_.substr(pos_), &used);
      } catch (const std::exception&) { // out_of_range (1e999) or a lone '.'
        fail("'" + text_.substr(pos_, 20) + "' is not a number in range");
      }
      pos_ += used;
      return v;
    }
    std::string name;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
      name += text_[pos_++];
    if (name.empty()) fail(pos_ < text_.size() ? "unexpected '" + text_.substr(pos_, 1) + "'" : "unexpected end");
    if (accept('(')) return call(name);
    if (name == "pi") return M_PI;
    auto it = ctx_.vars_.find(name);
    if (it == ctx_.vars_.end()) fail("unknown name '" + name + "'");
    return it->second;
  }
  double call(const std::string& f) {
    std::vector<double> args;
    if (!accept(')')) {
      do args.push_back(logicalOr());
      while (accept(','));
      if (!accept(')')) fail("missing ')' after the arguments of " + f);
    }
    auto need = [&](std::size_t n) {
      if (args.size() != n) fail(f + " takes " + std::to_string(n) + " argument(s)");
    };
    if (f == "sin") {
      need(1);
      return std::sin(args[0]);
    }
    if (f == "cos") {
      need(1);
      return std::cos(args[0]);
    }
    if (f == "tan") {
      need(1);
      return std::tan(args[0]);
    }
    if (f == "sqrt") {
      need(1);
      if (args[0] < 0) fail("sqrt of a negative number");
      return std::sqrt(args[0]);
    }
    if (f == "abs") {
      need(1);
      return std::abs(args[0]);
    }
    if (f == "floor") {
      need(1);
      return std::floor(args[0]);
    }
    if (f == "min") {
      need(2);
      return std::min(args[0], args[1]);
    }
    if (f == "max") {
      need(2);
      return std::max(args[0], args[1]);
    }
    if (f == "uniform") {
      need(2);
      if (!(args[0] <= args[1]) || !std::isfinite(args[0]) || !std::isfinite(args[1]))
        fail("uniform(a, b) needs finite a <= b");
      return std::uniform_real_distribution<double>(args[0], args[1])(ctx_.rng_);
    }
    if (f == "pick") {
      need(1);
      if (!(args[0] >= 1 && args[0] <= 1e6)) fail("pick(n) needs 1 <= n <= 1000000");
      return double(std::uniform_int_distribution<int>(0, int(args[0]) - 1)(ctx_.rng_));
    }
    fail("unknown function '" + f + "'");
  }

  const std::string& text_;
  ExpressionContext& ctx_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

double ExpressionContext::eval(const std::string& text) { return ExpressionParser(text, *this).parse(); }

} // namespace adarpg::sim

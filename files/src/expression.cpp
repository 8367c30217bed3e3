#include "vsim/files/expression.hpp"

#include "vsim/files/text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

namespace vsim::files {
namespace {

// Recursive-descent parser: expr := term (('+'|'-') term)*; term := unary (('*'|'/') unary)*;
// unary := ('-'|'+') unary | power; power := primary ('^' unary)? (right-associative, and
// binding tighter than unary minus, so -2^2 = -4 and 2^-1 = 0.5, as in mathematics);
// primary := number | name | name '(' args ')' | '(' expr ')'.
// Nesting (parentheses, calls, unary signs, powers) is limited to kMaxExpressionDepth levels, so
// a hostile expression is an error, not a stack overflow.
class Parser {
 public:
  Parser(const std::string& s, const NameLookup& lookup) : s_(s), lookup_(lookup) {}

  double parse() {
    const double v = expr();
    skip();
    if (pos_ != s_.size()) fail("an operator or the end of the expression");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& expected) const {
    std::string found = pos_ < s_.size() ? "'" + s_.substr(pos_, 1) + "'" : "the end";
    throw ExpressionError("in expression \"" + shown() + "\" at column " +
                          std::to_string(pos_ + 1) + ": expected " + expected + ", found " + found);
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  // One level of nesting for the lifetime of the guard.
  struct Nest {
    explicit Nest(Parser& p) : p_(p) {
      if (++p_.depth_ > kMaxExpressionDepth)
        throw ExpressionError("in expression \"" + p_.shown() + "\" at column " +
                              std::to_string(p_.pos_ + 1) + ": nested more than " +
                              std::to_string(kMaxExpressionDepth) +
                              " levels deep (parentheses, function calls or signs)");
    }
    ~Nest() { --p_.depth_; }
    Parser& p_;
  };
  // The expression as echoed in messages: at most 80 characters.
  std::string shown() const { return escape_text(s_, 80); }
  bool accept(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double expr() {
    double v = term();
    for (;;) {
      if (accept('+')) v += term();
      else if (accept('-')) v -= term();
      else return v;
    }
  }
  double term() {
    double v = unary();
    for (;;) {
      if (accept('*')) v *= unary();
      else if (accept('/')) v /= unary();
      else return v;
    }
  }
  double unary() {
    if (accept('-')) {
      const Nest nest(*this);
      return -unary();
    }
    if (accept('+')) {
      const Nest nest(*this);
      return unary();
    }
    return power();
  }
  double power() {
    const double base = primary();
    if (accept('^')) {
      const Nest nest(*this);
      return std::pow(base, unary());
    }
    return base;
  }
  double primary() {
    skip();
    if (accept('(')) {
      const Nest nest(*this);
      const double v = expr();
      if (!accept(')')) fail("')'");
      return v;
    }
    if (pos_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.')) {
      const char* begin = s_.c_str() + pos_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin) fail("a number");
      pos_ += static_cast<std::size_t>(end - begin);
      return v;
    }
    if (pos_ < s_.size() && (std::isalpha(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) {
      const std::size_t start = pos_;
      while (pos_ < s_.size() &&
             (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
        ++pos_;
      const std::string name = s_.substr(start, pos_ - start);
      if (accept('(')) return call(name, start);
      if (name == "pi") return std::numbers::pi;
      if (auto v = lookup_(name)) return *v;
      pos_ = start;
      throw ExpressionError("in expression \"" + shown() + "\": unknown name '" + name + "'");
    }
    fail("a number, a name or '('");
  }
  double call(const std::string& f, std::size_t start) {
    const Nest nest(*this);
    std::vector<double> args;
    if (!accept(')')) {
      do args.push_back(expr());
      while (accept(','));
      if (!accept(')')) fail("',' or ')'");
    }
    auto need = [&](std::size_t n) {
      if (args.size() != n)
        throw ExpressionError("in expression \"" + shown() + "\": function '" + f + "' takes " +
                              std::to_string(n) + " argument(s), got " +
                              std::to_string(args.size()));
    };
    if (f == "sqrt") return need(1), std::sqrt(args[0]);
    if (f == "abs") return need(1), std::fabs(args[0]);
    if (f == "sin") return need(1), std::sin(args[0]);
    if (f == "cos") return need(1), std::cos(args[0]);
    if (f == "tan") return need(1), std::tan(args[0]);
    if (f == "atan") return need(1), std::atan(args[0]);
    if (f == "exp") return need(1), std::exp(args[0]);
    if (f == "log") return need(1), std::log(args[0]);
    if (f == "atan2") return need(2), std::atan2(args[0], args[1]);
    if (f == "min") return need(2), std::fmin(args[0], args[1]);
    if (f == "max") return need(2), std::fmax(args[0], args[1]);
    pos_ = start;
    throw ExpressionError("in expression \"" + shown() + "\": unknown function '" + f + "'");
  }

  const std::string& s_;
  const NameLookup& lookup_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

double evaluate_expression(const std::string& text, const NameLookup& lookup) {
  const double v = Parser(text, lookup).parse();
  if (!is_normal_number(v))
    throw ExpressionError("expression \"" + escape_text(text, 80) + "\" does not evaluate to " +
                          (std::isfinite(v)
                               ? "a normal number (it is subnormal, " + format_number(v) + ")"
                               : std::string("a finite number")));
  return v;
}

std::string substitute_expressions(const std::string& text, const NameLookup& lookup) {
  std::string out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t open = text.find("${", pos);
    if (open == std::string::npos) {
      out += text.substr(pos);
      break;
    }
    const std::size_t close = text.find('}', open);
    if (close == std::string::npos)
      throw ExpressionError("unterminated '${' in \"" + escape_text(text, 80) + "\"");
    out += text.substr(pos, open - pos);
    out += format_number(evaluate_expression(text.substr(open + 2, close - open - 2), lookup));
    pos = close + 1;
  }
  return out;
}

std::optional<double> parse_number(const std::string& text) {
  std::size_t b = 0, e = text.size();
  while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
  if (b == e) return std::nullopt;
  const std::string t = text.substr(b, e - b);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || !is_normal_number(v)) return std::nullopt;
  return v;
}

std::string format_number(double v) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace vsim::files

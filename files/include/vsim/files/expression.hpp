// Arithmetic expressions over named parameters, as used in ${...} substitutions of model files
// and in --set values: numbers, names, + - * / ^, parentheses, unary minus, and the functions
// sqrt, abs, sin, cos, tan, atan, atan2, exp, log, min, max, and the constant pi.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace vsim::files {

class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How deeply an expression may nest (parentheses, function calls, unary signs): deeper is an
/// ExpressionError, not a stack overflow.
inline constexpr int kMaxExpressionDepth = 256;

/// Looks up a name; returns nullopt for an unknown name.
using NameLookup = std::function<std::optional<double>(const std::string&)>;

/// Evaluates `text`; throws ExpressionError saying what was expected and where.
double evaluate_expression(const std::string& text, const NameLookup& lookup);

/// Replaces every ${expr} in `text` by its value (shortest round-trip formatting).
std::string substitute_expressions(const std::string& text, const NameLookup& lookup);

/// Parses a plain number (the whole string); nullopt if it is not one, or if it is not finite
/// or subnormal (below 2.2e-308 in magnitude, not zero: a typo or a hostile input, never a
/// physical value).
std::optional<double> parse_number(const std::string& text);

/// Formats a double so that it reads back exactly.
std::string format_number(double v);

}  // namespace vsim::files

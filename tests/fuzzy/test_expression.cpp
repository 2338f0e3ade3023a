// Tests of fuzzy/expression.hpp: values against the same formula typed in C++ (<cmath>), the
// precedence and associativity of fuzzylite 6.0's Function (checked by hand and, when the library
// is installed, against fl::Function itself), the limits (stack depth, nesting), and errors with
// their columns.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/expression.hpp"

#ifdef FUZZYTRACK_HAVE_FUZZYLITE
#include <fl/Headers.h>
#endif

namespace {

using fuzzy::Expression;

const std::vector<std::string> xyz = {"x", "y", "z"};

double eval(const std::string& text, double x = 0.0, double y = 0.0, double z = 0.0) {
  const Expression e = Expression::parse(text, xyz);
  const double v[] = {x, y, z};
  return e.evaluate(v);
}

void expect_error(const std::string& text, int column, const std::string& needle) {
  try {
    (void)Expression::parse(text, xyz);
    FAIL("expected an error at column " << column << " for '" << text << "'");
  } catch (const fuzzy::Error& e) {
    INFO(e.what());
    REQUIRE(e.location().has_value());
    CHECK(e.location()->line == 1);
    CHECK(e.location()->column == column);
    CHECK(std::string(e.what()).find(needle) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("expression: values against the same formula in C++", "[expression]") {
  for (double x : {0.1, 0.5, 1.0, 2.0, 3.0, 7.25, -4.5}) {
    INFO("x = " << x);
    CHECK(eval("sin(x)/x", x) == std::sin(x) / x);
    CHECK(eval("sin(x) / x", x) == std::sin(x) / x);
    CHECK(eval("fabs(x - y)", x, 2.5) == std::fabs(x - 2.5));
    CHECK(eval("abs(x-y)", x, 2.5) == std::fabs(x - 2.5));
    CHECK(eval("x*x*x - 2*x + 1", x) == x * x * x - 2 * x + 1);
    CHECK(eval("exp(-x^2/2)", x) == std::exp(-std::pow(x, 2.0) / 2));
    CHECK(eval("sqrt(fabs(x)) + log(1 + fabs(x))", x) ==
          std::sqrt(std::fabs(x)) + std::log(1 + std::fabs(x)));
    CHECK(eval("atan2(x, y)", x, 3.0) == std::atan2(x, 3.0));
    CHECK(eval("pow(fabs(x), 0.3)", x) == std::pow(std::fabs(x), 0.3));
    CHECK(eval("fmod(x, 0.7)", x) == std::fmod(x, 0.7));
    CHECK(eval("x % 0.7", x) == std::fmod(x, 0.7));
    CHECK(eval("min(x, y) + max(x, y)", x, 1.5) == std::fmin(x, 1.5) + std::fmax(x, 1.5));
    CHECK(eval("cos(x) * cosh(x/10) - tan(x/10) + tanh(x) + sinh(x/4)", x) ==
          std::cos(x) * std::cosh(x / 10) - std::tan(x / 10) + std::tanh(x) + std::sinh(x / 4));
    CHECK(eval("log10(fabs(x)) + log1p(fabs(x)) + expm1(x/8)", x) ==
          std::log10(std::fabs(x)) + std::log1p(std::fabs(x)) + std::expm1(x / 8));
    CHECK(eval("ceil(x) + floor(x)", x) == std::ceil(x) + std::floor(x));
    CHECK(eval("asinh(x) + atan(x) + acosh(1 + fabs(x)) + atanh(x/10) + asin(x/10) + acos(x/10)", x) ==
          std::asinh(x) + std::atan(x) + std::acosh(1 + std::fabs(x)) + std::atanh(x / 10) +
              std::asin(x / 10) + std::acos(x / 10));
  }
}

TEST_CASE("expression: precedence and associativity as fuzzylite", "[expression]") {
  CHECK(eval("2^3^2") == 512.0);  // right-associative
  CHECK(eval("(2^3)^2") == 64.0);
  CHECK(eval("2*3^2") == 18.0);  // ^ above *
  CHECK(eval("7%3") == 1.0);
  CHECK(eval("2+3*4") == 14.0);
  CHECK(eval("(2+3)*4") == 20.0);
  CHECK(eval("8/2/2") == 2.0);  // left-associative
  CHECK(eval("1 - 1 - 1") == -1.0);
  CHECK(eval("7 % 4 * 2") == 6.0);  // % with * and /, left to right
  // ~ is fuzzylite's negation and binds tighter than ^; unary - (ours) binds below ^.
  CHECK(eval("~2^2") == 4.0);
  CHECK(eval("2^~2") == 0.25);
  CHECK(eval("2^~2^2") == 16.0);
  CHECK(eval("-2^2") == -4.0);
  CHECK(eval("2^-1") == 0.5);
  CHECK(eval("2*-3") == -6.0);
  CHECK(eval("--3") == 3.0);
  CHECK(eval("+3") == 3.0);
  CHECK(eval("~7%3") == std::fmod(-7.0, 3.0));
  // Logic: 1 means true, within fuzzylite's 1e-6.
  CHECK(eval("1 and 1") == 1.0);
  CHECK(eval("2 and 2") == 0.0);
  CHECK(eval("1 and 0.9999999") == 1.0);
  CHECK(eval("0 or 1") == 1.0);
  CHECK(eval("1 or 1 and 0") == 1.0);  // and above or
  CHECK(eval("0 and 1 or 1") == 1.0);
  CHECK(eval("1 + 2 and 3") == 0.0);  // arithmetic above logic
  CHECK(eval("!0") == 1.0);
  CHECK(eval("!1") == 0.0);
  CHECK(eval("!2") == 1.0);
  CHECK(eval("!!1") == 1.0);
  CHECK(eval("eq(1, 1.0000001)") == 1.0);
  CHECK(eval("eq(1, 1.00001)") == 0.0);
  CHECK(eval("neq(1, 2)") == 1.0);
  CHECK(eval("gt(1.0000001, 1)") == 0.0);
  CHECK(eval("gt(2, 1)") == 1.0);
  CHECK(eval("ge(0.9999999, 1)") == 1.0);
  CHECK(eval("lt(0.9999999, 1)") == 0.0);
  CHECK(eval("le(1.0000001, 1)") == 1.0);
  CHECK(eval("eq(nan, nan)") == 1.0);
  // round as fuzzylite: half away from zero via floor(x + 0.5)
  CHECK(eval("round(2.5)") == 3.0);
  CHECK(eval("round(~2.5)") == -3.0);
  CHECK(eval("round(0.49999999999999994)") == 1.0);
  // min and max ignore NaN like fuzzylite's Op::min/max
  CHECK(eval("min(nan, 1)") == 1.0);
  CHECK(eval("max(1, nan)") == 1.0);
  // numbers
  CHECK(eval("1e3") == 1000.0);
  CHECK(eval("1.5e-3") == 1.5e-3);
  CHECK(eval("1E+2") == 100.0);
  CHECK(eval(".5 + 5.") == 5.5);
  CHECK(eval("inf") == std::numeric_limits<double>::infinity());
  CHECK(std::isnan(eval("nan")));
  CHECK(std::isnan(eval("0 % 0")));
  CHECK(eval("1/0") == std::numeric_limits<double>::infinity());
}

TEST_CASE("expression: uses, text and the postfix program", "[expression]") {
  const std::vector<std::string> names = {"a", "b", "c", "d"};
  const Expression e = Expression::parse("fabs(d - b) + d * 2", names);
  CHECK(e.text() == "fabs(d - b) + d * 2");
  CHECK(e.uses() == std::vector<std::size_t>{1, 3});
  CHECK(e.postfix() == "$3 $1 - abs $3 2 * +");  // fabs and abs are one function
  CHECK(e.stack_depth() == 3);
  CHECK(Expression::parse("2^3^2", names).postfix() == "2 3 2 ^ ^");
  CHECK(Expression::parse("1+(2+(3+4))", names).stack_depth() == 4);
  const Expression empty;
  const double none[] = {0.0};
  CHECK(std::isnan(empty.evaluate(none)));
  // copies evaluate the same
  const Expression copy = e;
  const double v[] = {0, 1.5, 0, 4};
  CHECK(copy.evaluate(v) == e.evaluate(v));
  CHECK(e.evaluate(v) == std::fabs(4 - 1.5) + 4 * 2);
}

TEST_CASE("expression: limits on depth and nesting", "[expression]") {
  // Left-nested parentheses need a shallow stack but deep recursion: refused past max_nesting.
  std::string deep(100000, '(');
  deep += "1";
  expect_error(deep, static_cast<int>(Expression::max_nesting) + 1, "nested deeper than");
  std::string chain;
  for (int i = 0; i < 1000; ++i) chain += "-";
  expect_error(chain + "1", static_cast<int>(Expression::max_nesting) + 1, "nested deeper than");
  // Right-nested sums need one stack slot per level.
  std::string right;
  for (int i = 0; i < 70; ++i) right += "1+(";
  right += "1";
  for (int i = 0; i < 70; ++i) right += ")";
  expect_error(right, 3 * 64 + 1, "evaluation stack deeper than 64");  // the 65th "1"
  // Just inside the limit: 63 nested pairs need 64 slots.
  std::string ok;
  for (int i = 0; i < 63; ++i) ok += "1+(";
  ok += "1";
  for (int i = 0; i < 63; ++i) ok += ")";
  const Expression e = Expression::parse(ok, xyz);
  CHECK(e.stack_depth() == 64);
  const double v[] = {0, 0, 0};
  CHECK(e.evaluate(v) == 64.0);
  // A long flat sum is fine.
  std::string flat = "x";
  for (int i = 0; i < 5000; ++i) flat += "+x";
  CHECK(Expression::parse(flat, xyz).evaluate(std::vector<double>{1, 0, 0}) == 5001.0);
}

TEST_CASE("expression: errors carry the column", "[expression]") {
  expect_error("", 1, "empty");
  expect_error("   ", 4, "empty");
  expect_error("x +", 4, "found the end of the formula");
  expect_error("(x + 1", 7, "expected ')'");
  expect_error("x + 1)", 6, "unbalanced ')'");
  expect_error("x y", 3, "expected an operator");
  expect_error("sin(x) + xx", 10, "unknown variable 'xx' (did you mean 'x'?)");
  expect_error("sqrtt(x)", 1, "unknown function 'sqrtt' (did you mean 'sqrt'?)");
  expect_error("2 * sin x", 5, "needs its argument in parentheses");
  expect_error("max(1)", 6, "takes 2 arguments");
  expect_error("max(1, 2, 3)", 11, "takes 2 arguments");
  expect_error("sin()", 5, "found none");
  expect_error("1.5e", 1, "exponent has no digits");
  expect_error("2x", 1, "malformed number '2x'");
  expect_error("1.2.3", 1, "malformed number");
  expect_error("1e400", 1, "out of range for a double (its magnitude is above 1.8e308)");
  expect_error("x $ 1", 3, "expected an operator");
  expect_error("x * ", 5, "found the end");
  expect_error("and 1", 1, "expected an operand");
  expect_error("x + )", 5, "expected an operand before ')'");
  expect_error("1 , 2", 3, "expected an operator");
}

TEST_CASE("expression: the same values as fuzzylite's fl::Function", "[expression][peers]") {
#ifndef FUZZYTRACK_HAVE_FUZZYLITE
  WARN("skipped: libfuzzylite not found at configure time (apt-get install libfuzzylite-dev)");
#else
  const std::vector<std::string> formulas = {
      "sin(x)/x",
      "fabs(x-y)",
      "2^3^2",
      "~2^2",
      "2^~2^2",
      "7%3",
      "x%y",
      "~x%y",
      "x*y+z/2-1",
      "(x+y)*(z-x)",
      "x^y",
      "x^0.5*y",
      "exp(~x^2/2)",
      "sqrt(fabs(x))",
      "log(1+fabs(y))",
      "log10(2+z)",
      "atan2(x,y)",
      "pow(fabs(x),y)",
      "fmod(x,y)",
      "min(x,y)+max(y,z)",
      "x and y",
      "x or y",
      "!x",
      "x and y or z",
      "gt(x,y)",
      "ge(x,y)",
      "eq(x,y)",
      "neq(x,y)",
      "le(x,y)",
      "lt(x,y)",
      "round(x*3)",
      "ceil(x)+floor(y)",
      "cos(x)*cosh(y/4)",
      "tan(x/3)+tanh(y)",
      "sinh(z/3)",
      "asin(x/8)+acos(y/8)",
      "atan(z)",
      "log1p(fabs(z))",
      "asinh(x)+atanh(y/8)",
      "acosh(2+fabs(z))",
      "abs(x)-abs(y)",
      "1e3*x",
      "x-y-z",
      "x/y/z",
      "x*y%z",
      "1 + 2 and 3",
      "x^y^z",
      ".5*x+5.*y",
  };
  const double samples[][3] = {{0.5, 0.25, 2.0},  {1.0, 1.0, 0.0},   {3.0, 2.0, -1.5},     {-2.5, 0.75, 4.0},
                               {7.25, -3.0, 1.0}, {1e-3, 2.5, -0.5}, {1.0000001, 1.0, 1.0}};
  for (const auto& f : formulas) {
    INFO("formula " << f);
    const Expression ours = Expression::parse(f, xyz);
    for (const auto& s : samples) {
      std::map<std::string, fl::scalar> vars{{"x", s[0]}, {"y", s[1]}, {"z", s[2]}};
      fl::Function theirs("f");
      theirs.variables = vars;
      theirs.load(f);
      const double expected = theirs.evaluate(&vars);
      const double got = ours.evaluate(s);
      INFO("x=" << s[0] << " y=" << s[1] << " z=" << s[2] << " fuzzylite " << expected << " ours " << got);
      if (std::isnan(expected)) {
        CHECK(std::isnan(got));
      } else if (std::isinf(expected)) {
        CHECK(got == expected);
      } else {
        CHECK(std::fabs(got - expected) <= 1e-15 * std::max(1.0, std::fabs(expected)));
      }
    }
  }
#endif
}

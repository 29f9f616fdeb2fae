// Printing cannot be misread (reflect/print.hpp): a parser written here from the documented
// grammar, not from the printer, reads the printed text back into (coefficient, blade) pairs,
// and gets every coefficient back exactly (printed with max_digits10), for random dense values
// in 3D and 2D with exponents of both signs, negative coefficients, NaN (both sign bits) and
// ±Inf, in double and cpp_bin_float_50; and at the default precision 6 it gets what that
// precision formats. The old form 2.5e1 would parse as the number 25 and fail here.
//
// Grammar (docs/reference.md, printing): terms joined by " + " / " - " (the first term's minus
// is attached: "-2 e1"); a term is "<number> <blade>", "<blade>" (coefficient 1), or "<number>"
// (the scalar); a number is the stream's text of |c| (digits, '.', an exponent, inf, nan).
#include <catch2/catch.hpp>

#include <rga/planar.hpp>
#include <rga/rga.hpp>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using big = boost::multiprecision::cpp_bin_float_50;

template <class T>
T parse_number(const std::string& s) {
  if (s == "inf") return std::numeric_limits<T>::infinity();
  if (s == "nan") return std::numeric_limits<T>::quiet_NaN();
  REQUIRE(!s.empty());
  REQUIRE(((s[0] >= '0' && s[0] <= '9') || s[0] == '.'));
  if constexpr (std::is_same_v<T, double>) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    REQUIRE(*end == '\0');  // the whole token is one number: nothing of a blade in it
    return v;
  } else {
    return T(s);
  }
}

// The printed text as blade name -> coefficient ("1" for the scalar).
template <class T>
std::map<std::string, T> parse(const std::string& text) {
  std::vector<std::string> tok;
  std::istringstream in(text);
  for (std::string t; in >> t;) tok.push_back(t);
  // Re-split on single spaces as well: no doubled or missing spaces.
  std::string joined;
  for (const auto& t : tok) joined += (joined.empty() ? "" : " ") + t;
  REQUIRE(joined == text);
  std::map<std::string, T> r;
  if (text == "0") return r;
  std::size_t i = 0;
  bool first = true;
  while (i < tok.size()) {
    bool negative = false;
    if (!first) {
      REQUIRE((tok[i] == "+" || tok[i] == "-"));
      negative = tok[i] == "-";
      ++i;
      REQUIRE(i < tok.size());
    } else if (tok[i][0] == '-') {
      negative = true;
      tok[i].erase(0, 1);
    }
    first = false;
    T c = T(1);
    std::string blade = "1";
    if (tok[i][0] != 'e') c = parse_number<T>(tok[i++]);
    if (i < tok.size() && tok[i][0] == 'e') blade = tok[i++];
    REQUIRE(r.count(blade) == 0);
    r[blade] = negative ? T(-c) : c;
  }
  return r;
}

template <class T>
bool same(const T& a, const T& b) {
  using std::isnan;
  using boost::multiprecision::isnan;
  if (isnan(a) || isnan(b)) return isnan(a) && isnan(b);
  return a == b;
}

// Random coefficients: mantissas at random with exponents up to ±(a quarter of the range),
// exact small integers, 1, zeros (left out by the printer), NaN of either sign, ±Inf.
template <class T>
T random_coefficient(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<double> m(-1, 1);
  const int e = std::numeric_limits<double>::max_exponent10 / 4;
  std::uniform_int_distribution<int> ex(-e, e);
  switch (kind(rng)) {
    case 0: return T(0);
    case 1: return T(std::uniform_int_distribution<int>(-20, 20)(rng));
    case 2: return kind(rng) < 5 ? T(1) : T(-1);
    case 3: return kind(rng) < 5 ? std::numeric_limits<T>::quiet_NaN() : T(-std::numeric_limits<T>::quiet_NaN());
    case 4: return kind(rng) < 5 ? std::numeric_limits<T>::infinity() : T(-std::numeric_limits<T>::infinity());
    default: {
      using std::pow;
      using boost::multiprecision::pow;
      // In big, a mantissa with more digits than a double has.
      T mant = T(m(rng));
      if constexpr (!std::is_same_v<T, double>) mant += T(m(rng)) * pow(T(2), -60);
      return mant * pow(T(10), ex(rng));
    }
  }
}

template <class Alg, class T>
void round_trip(std::uint64_t seed) {
  constexpr std::size_t n = rga::blade_count<Alg>;
  using dense = rga::basic_multivector<Alg, T, rga::full_shape<Alg>>;
  std::mt19937_64 rng(seed);
  int exponents = 0;
  for (int it = 0; it < 400; ++it) {
    std::array<T, n> c{};
    for (auto& x : c) x = random_coefficient<T>(rng);
    const dense v(c);
    for (const int precision : {std::numeric_limits<T>::max_digits10, 6}) {
      std::ostringstream os;
      os << std::setprecision(precision) << v;
      const std::string text = os.str();
      if (text.find("e+") != text.npos || text.find("e-") != text.npos) ++exponents;
      INFO(text);
      const auto back = parse<T>(text);
      for (std::size_t i = 0; i < n; ++i) {
        const std::string name(rga::blade_name<Alg>(i));
        if (c[i] == T(0)) {
          CHECK(back.count(name) == 0);
          continue;
        }
        REQUIRE(back.count(name) == 1);
        // At full precision the value itself; at precision 6 what that precision formats.
        T want = c[i];
        if (precision == 6) {
          std::ostringstream one;
          one << std::setprecision(6) << (c[i] < T(0) ? T(-c[i]) : c[i]);
          const std::string s = one.str();
          want = s == "-nan" ? std::numeric_limits<T>::quiet_NaN() : parse_number<T>(s);
          if (c[i] < T(0)) want = -want;
        }
        CHECK(same(back.at(name), want));
      }
    }
  }
  CHECK(exponents > 100);  // the cases that matter were exercised
}

template <class X>
std::string str(const X& x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace

TEST_CASE("printed 3D values read back exactly: double", "[print]") { round_trip<rga::rigid3, double>(1); }
TEST_CASE("printed 2D values read back exactly: double", "[print]") { round_trip<rga::rigid2, double>(2); }
TEST_CASE("printed 3D values read back exactly: cpp_bin_float_50", "[print]") { round_trip<rga::rigid3, big>(3); }
TEST_CASE("printed 2D values read back exactly: cpp_bin_float_50", "[print]") { round_trip<rga::rigid2, big>(4); }

TEST_CASE("the printed form of exponents and non-finite coefficients", "[print]") {
  using namespace rga;
  CHECK(str(2.5 * e1 + 4.0 * e2 + 3.0 * e3 + e4) == "2.5 e1 + 4 e2 + 3 e3 + e4");
  CHECK(str(1e-7 * e41 - 2.5e20 * e23) == "1e-07 e41 - 2.5e+20 e23");
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(str(point<double>{inf, -inf, nan, 1}) == "inf e1 - inf e2 + nan e3 + e4");
  CHECK(str(point<double>{-nan, 0, 0, 1}) == "-nan e1 + e4");
  CHECK(str(magnitude<double>{1e-300, -1}) == "1e-300 - e1234");
  CHECK(str(planar::point<double>{0.5, -1e10, 1}) == "0.5 e1 - 1e+10 e2 + e3");
  std::ostringstream hex;
  hex << std::hexfloat << 12.0 * e1;
  CHECK(hex.str() == "0x1.8p+3 e1");
  // The rule for a coefficient text that is not one number (a custom scalar printing a sum).
  STATIC_REQUIRE(rga::detail::needs_parentheses("a + b"));
  STATIC_REQUIRE(rga::detail::needs_parentheses("1-2"));
  STATIC_REQUIRE(!rga::detail::needs_parentheses("1e-07"));
  STATIC_REQUIRE(!rga::detail::needs_parentheses("-nan"));
}

TEST_CASE("showpos and a field width do not change a value's printed form", "[print]") {
  const rga::point<double> p{1, -2, 3};
  std::ostringstream plain, flagged;
  plain << p << '|';
  flagged << std::showpos << std::setw(10) << p << '|';
  CHECK(plain.str() == "e1 - 2 e2 + 3 e3 + e4|");
  CHECK(flagged.str() == plain.str());
  // The stream's other format flags still apply to every coefficient.
  std::ostringstream fixed;
  fixed << std::fixed << std::setprecision(1) << rga::point<double>{0.25, 2, 3};
  CHECK(fixed.str() == "0.2 e1 + 2.0 e2 + 3.0 e3 + 1.0 e4");
}

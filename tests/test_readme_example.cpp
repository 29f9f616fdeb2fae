// The README shows examples/quickstart.cpp verbatim between the markers
// <!-- quickstart begin --> and <!-- quickstart end -->: this test fails when they drift apart.
// It also keeps the README what issue 15 asks of it: at most 12 KB (measurements live in docs/),
// every relative link pointing at a file of the checkout, and the printed output it quotes the
// output rga prints.
#include <catch2/catch.hpp>

#include <rga/rga.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::string source_dir() {
  std::string here = __FILE__;  // .../tests/test_readme_example.cpp
  return here.substr(0, here.rfind("/tests/"));
}
}  // namespace

TEST_CASE("README quick-start block is examples/quickstart.cpp") {
  const std::string readme = slurp(source_dir() + "/README.md");
  const std::string example = slurp(source_dir() + "/examples/quickstart.cpp");
  const std::string begin = "<!-- quickstart begin -->\n```cpp\n", end = "```\n<!-- quickstart end -->";
  const auto b = readme.find(begin);
  const auto e = readme.find(end);
  REQUIRE(b != std::string::npos);
  REQUIRE(e != std::string::npos);
  const std::string shown = readme.substr(b + begin.size(), e - b - begin.size());
  CHECK(shown == example);
}

TEST_CASE("README is at most 12 KB") {
  const std::string readme = slurp(source_dir() + "/README.md");
  INFO("README.md has " << readme.size() << " bytes; move details to docs/");
  CHECK(readme.size() <= 12 * 1024);
}

TEST_CASE("README's relative links name files of the checkout") {
  const std::string readme = slurp(source_dir() + "/README.md");
  const std::regex link(R"(\]\(([^)#:]+)(#[^)]*)?\))");  // ](path) or ](path#anchor), no scheme
  int links = 0;
  for (auto it = std::sregex_iterator(readme.begin(), readme.end(), link); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[1];
    INFO(target);
    CHECK(std::filesystem::exists(source_dir() + "/" + target));
    ++links;
  }
  CHECK(links > 10);
}

TEST_CASE("the output the README quotes is what the quick start prints") {
  using namespace rga;
  const std::string readme = slurp(source_dir() + "/README.md");
  // The quick start's values, computed again here.
  const line<double> l = wedge(point<double>{1, 2, 3}, point<double>{4, 6, 3});
  const point<double> x = euclidean(antiwedge(plane<double>{0, -1, 0, 4}, l));
  std::ostringstream sl, sx;
  sl << "`l = " << l << "`";
  sx << "`" << x << "`";
  CHECK(readme.find(sl.str()) != std::string::npos);
  CHECK(readme.find(sx.str()) != std::string::npos);
}

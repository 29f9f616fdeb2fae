// The tree laid out by algebra (docs/architecture.md), checked on the headers' text:
//  * every #include goes to the same layer or an earlier one: core/ 1, expr/ 2, reflect/ 3, ops/ 4,
//    rigid3/ and rigid2/ 5 (neither includes the other), adapt/ 6, the top-level headers 7;
//  * the include graph has no cycle;
//  * core/ and ops/ name no algebra (no rigid3, rigid2 or planar outside comments);
//  * rga::planar offers every generic operation: each public function of the generic headers
//    is in planar.hpp's using-declarations or in `not_in_planar` below, with the reason.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace fs = std::filesystem;

namespace {

const fs::path root = RGA_INCLUDE_DIR;  // <source>/include/rga

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Header path relative to include/rga, with '/' separators.
std::vector<std::string> headers() {
  std::vector<std::string> all;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.path().extension() == ".hpp") all.push_back(fs::relative(e.path(), root).generic_string());
  std::sort(all.begin(), all.end());
  return all;
}

std::string folder(const std::string& h) {
  const auto s = h.find('/');
  return s == std::string::npos ? std::string() : h.substr(0, s);
}

int layer(const std::string& h) {
  static const std::map<std::string, int> layers{{"core", 1},   {"expr", 2},   {"reflect", 3}, {"ops", 4},
                                                 {"rigid3", 5}, {"rigid2", 5}, {"adapt", 6},   {"", 7}};
  const auto it = layers.find(folder(h));
  return it == layers.end() ? 0 : it->second;
}

// The rga headers a header includes ("..." includes, resolved against its folder).
std::vector<std::string> includes_of(const std::string& h) {
  std::vector<std::string> out;
  static const std::regex inc(R"re(#include "([^"]+)")re");
  const std::string text = read(root / h);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), inc); it != std::sregex_iterator(); ++it) {
    const fs::path target = (fs::path(h).parent_path() / (*it)[1].str()).lexically_normal();
    out.push_back(target.generic_string());
  }
  return out;
}

// The text without // comments and string literals (what the compiler reads as names).
std::string code_of(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  std::string line;
  static const std::regex strings(R"re("([^"\\]|\\.)*")re");
  while (std::getline(in, line)) {
    const auto c = line.find("//");
    out += std::regex_replace(c == std::string::npos ? line : line.substr(0, c), strings, "\"\"") + '\n';
  }
  return out;
}

}  // namespace

TEST_CASE("every include goes to the same layer or an earlier one") {
  const auto all = headers();
  REQUIRE(all.size() > 40);
  for (const auto& h : all) {
    INFO(h);
    REQUIRE(layer(h) != 0);  // a new folder needs a layer here and in docs/architecture.md
    for (const auto& t : includes_of(h)) {
      INFO("includes " << t);
      REQUIRE(fs::exists(root / t));
      CHECK(layer(t) <= layer(h));
      if (layer(t) == layer(h) && layer(h) != 7) CHECK(folder(t) == folder(h));  // rigid3 and rigid2 apart
    }
  }
}

TEST_CASE("the include graph has no cycle") {
  std::map<std::string, std::vector<std::string>> graph;
  for (const auto& h : headers()) graph[h] = includes_of(h);
  std::map<std::string, int> state;  // 0 new, 1 on the path, 2 done
  std::vector<std::string> path;
  std::string cycle;
  const auto visit = [&](const auto& self, const std::string& h) -> void {
    state[h] = 1;
    path.push_back(h);
    for (const auto& t : graph[h]) {
      if (!cycle.empty()) break;
      if (state[t] == 1) {
        for (auto it = std::find(path.begin(), path.end(), t); it != path.end(); ++it) cycle += *it + " -> ";
        cycle += t;
      } else if (state[t] == 0) {
        self(self, t);
      }
    }
    path.pop_back();
    state[h] = 2;
  };
  for (const auto& [h, _] : graph)
    if (state[h] == 0 && cycle.empty()) visit(visit, h);
  INFO("cycle: " << cycle);
  CHECK(cycle.empty());
}

TEST_CASE("core/ and ops/ name no algebra") {
  static const std::regex algebra_name(R"(\b(rigid3|rigid2|planar)\b)");
  for (const auto& h : headers()) {
    if (folder(h) != "core" && folder(h) != "ops") continue;
    INFO(h);
    std::smatch m;
    const std::string code = code_of(read(root / h));
    const bool found = std::regex_search(code, m, algebra_name);
    INFO("names " << (found ? m.str() : std::string()));
    CHECK_FALSE(found);
  }
}

namespace {

// The functions and operators a generic header declares at namespace scope of rga (not in a
// nested namespace such as detail or precondition): lines at column 0 after the namespace opens.
std::set<std::string> public_functions(const std::string& h) {
  static const std::regex open(R"(^(RGA_BEGIN_NAMESPACE )?namespace [\w:]+ \{)");
  static const std::regex close(R"(^\}  // namespace)");
  static const std::regex function(
      R"(^(\[\[nodiscard\]\] )?((constexpr|inline|RGA_ALWAYS_INLINE|consteval) )*([\w:<>,]+[&*]? )+(operator(<<|\^|&|\*|/|\+|-|~|!|==)|\w+)\()");
  std::set<std::string> names;
  std::istringstream in(read(root / h));
  std::string line;
  int nested = 0;
  while (std::getline(in, line)) {
    if (std::regex_search(line, open)) {
      ++nested;
      continue;
    }
    if (std::regex_search(line, close)) {
      --nested;
      continue;
    }
    std::smatch m;
    if (nested == 0 && line.rfind('#', 0) != 0 && std::regex_search(line, m, function)) names.insert(m[5].str());
  }
  return names;
}

}  // namespace

TEST_CASE("rga::planar offers every generic operation") {
  // The generic headers: the products, values and operators of core/, the expressions of expr/,
  // printing and conversion of reflect/, and every operation of ops/.
  std::vector<std::string> generic{"core/arithmetic.hpp", "core/operators.hpp", "core/products.hpp",
                                   "core/multivector.hpp", "expr/expression.hpp", "expr/fuse.hpp",
                                   "expr/sandwich.hpp",    "reflect/describe.hpp", "reflect/print.hpp"};
  for (const auto& h : headers())
    if (folder(h) == "ops") generic.push_back(h);
  // Public names deliberately not taken into rga::planar, with the reason.
  const std::map<std::string, std::string> not_in_planar{
      {"make_result", "the engine's constructor of a product's result type (public for user kernels)"},
      {"assign_components", "the engine's member-wise assignment behind conversions"},
      {"set_slot", "the engine's slot access behind conversions"},
      {"exomorphism", "rga::planar has its own, on 3x3 matrices (planar.hpp)"},
      {"metric_exomorphism", "rga::planar has its own for rigid2 (planar.hpp)"},
      {"antimetric_exomorphism", "rga::planar has its own for rigid2 (planar.hpp)"},
      {"passing", "two lines of the plane meet or are parallel: they do not pass each other"},
      {"coplanar", "any four points of the plane are coplanar"},
  };
  const std::string planar = read(root / "planar.hpp");
  std::set<std::string> declared;
  static const std::regex using_decl(R"(using rga::(operator\S+|\w+);)");
  for (auto it = std::sregex_iterator(planar.begin(), planar.end(), using_decl); it != std::sregex_iterator(); ++it)
    declared.insert((*it)[1].str());
  REQUIRE(declared.size() > 40);
  std::size_t seen = 0;
  for (const auto& h : generic) {
    for (const auto& name : public_functions(h)) {
      ++seen;
      INFO(h << " declares rga::" << name);
      CHECK((declared.count(name) == 1 || not_in_planar.count(name) == 1));
    }
  }
  CHECK(seen > 60);
  // and the exceptions are still there to be excepted
  for (const auto& [name, why] : not_in_planar) {
    bool found = false;
    for (const auto& h : generic) found = found || public_functions(h).count(name) == 1;
    INFO(name << ": " << why);
    CHECK(found);
  }
}

// The lean entry header (docs/compile_time.md, the small TU): what it includes, directly or not,
// is no tracer (expr/), no reflection beyond the named types, no norms, matrices or batches.
TEST_CASE("rga/rigid3.hpp stays lean") {
  std::set<std::string> seen;
  std::vector<std::string> todo{"rigid3.hpp"};
  while (!todo.empty()) {
    const std::string h = todo.back();
    todo.pop_back();
    if (!seen.insert(h).second) continue;
    for (const auto& t : includes_of(h)) todo.push_back(t);
  }
  REQUIRE(seen.count("rigid3/transform.hpp") == 1);
  REQUIRE(seen.count("core/operators.hpp") == 1);
  for (const auto& h : seen) {
    INFO(h);
    CHECK(folder(h) != "expr");
    CHECK(folder(h) != "ops");
    CHECK(folder(h) != "adapt");
    CHECK((folder(h) != "reflect" || h == "reflect/describe.hpp"));
    CHECK(h.find("batch") == std::string::npos);
    CHECK(h != "rigid3/matrix.hpp");
    const std::string text = read(root / h);
    // <string_view> and <exception>: 0.18 and 0.01 G g++ instructions of the small TU's 1.7
    // (names are rga::name_view, core/name.hpp; std::exception comes with <new>).
    for (const char* heavy : {"<tuple>", "<string>", "<vector>", "<ostream>", "<iostream>", "<sstream>", "<span>",
                              "<ranges>", "<functional>", "<stdexcept>", "<string_view>", "<exception>"})
      CHECK(text.find(std::string("#include ") + heavy) == std::string::npos);
  }
}

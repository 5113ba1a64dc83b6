// The layout of the core: two folders, the kernels (core/astro/) below the catalogue
// (core/catalog/), and no kernel includes a catalogue header; every problem is defined in exactly
// one file under core/catalog/problems/, the registry (core/catalog/registry.cpp) lists each
// once, its id appears in no other core file, and the conic relations are written once, in
// core/astro/conic.hpp, never by hand in a problem file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "catalogue.hpp"

namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> filesUnder(const fs::path& dir, bool recursive) {
  std::vector<fs::path> out;
  auto keep = [&](const fs::directory_entry& e) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp")) out.push_back(e.path());
  };
  if (recursive)
    for (const auto& e : fs::recursive_directory_iterator(dir)) keep(e);
  else
    for (const auto& e : fs::directory_iterator(dir)) keep(e);
  return out;
}

// The code of a C++ file without its comments and string literals.
std::string codeOnly(const std::string& text) {
  static const std::regex strings(R"("(?:\\.|[^"\\])*")");
  static const std::regex lineComments(R"(//[^\n]*)");
  return std::regex_replace(std::regex_replace(text, lineComments, ""), strings, "\"\"");
}

const fs::path kCore = fs::path(APSIS_SOURCE_DIR) / "core";
const fs::path kAstro = kCore / "astro";
const fs::path kCatalog = kCore / "catalog";
const fs::path kProblems = kCatalog / "problems";

// The quoted includes of a file ("x.hpp"), comments left out.
std::vector<std::string> quotedIncludes(const std::string& text) {
  static const std::regex include(R"re((?:^|\n)[ \t]*#[ \t]*include[ \t]*"([^"]+)")re");
  std::string code = std::regex_replace(text, std::regex(R"(//[^\n]*)"), "");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(code.begin(), code.end(), include); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

TEST(Layout, EveryCoreFileIsAKernelACatalogueFileOrAProblem) {
  const std::vector<fs::path> all = filesUnder(kCore, true);
  ASSERT_GT(filesUnder(kAstro, false).size(), 20u);
  ASSERT_GT(filesUnder(kCatalog, false).size(), 10u);
  for (const auto& f : all) {
    const fs::path dir = f.parent_path();
    EXPECT_TRUE(dir == kAstro || dir == kCatalog || dir == kProblems)
        << f << " is outside core/astro/, core/catalog/ and core/catalog/problems/";
  }
}

TEST(Layout, NoKernelIncludesACatalogueHeader) {
  // The catalogue's headers by name, so that a relative path ("../catalog/types.hpp") or a bare
  // name ("types.hpp") is caught alike; the build's include path (CMakeLists.txt) refuses the
  // bare name too.
  std::vector<std::string> catalogue;
  for (const auto& dir : {kCatalog, kProblems})
    for (const auto& f : filesUnder(dir, false)) catalogue.push_back(f.filename().string());
  ASSERT_FALSE(catalogue.empty());
  int includes = 0;
  for (const auto& f : filesUnder(kAstro, false)) {
    for (const auto& inc : quotedIncludes(readAll(f))) {
      ++includes;
      const std::string name = fs::path(inc).filename().string();
      EXPECT_EQ(inc.find('/'), std::string::npos) << f.filename() << " includes " << inc << ": a kernel includes only its neighbours in core/astro/";
      EXPECT_TRUE(fs::exists(kAstro / name)) << f.filename() << " includes " << inc << ", which is not in core/astro/";
      for (const auto& c : catalogue) EXPECT_NE(name, c) << f.filename() << " includes the catalogue's " << c;
    }
  }
  EXPECT_GT(includes, 30);  // the walk saw the kernels' includes
}

TEST(Layout, PiAndTheDegreeAreWrittenOnceInAnglesHpp) {
  // kPi, kTwoPi, kDeg and kRad (core/astro/angles.hpp) are the only spellings of pi and of the
  // degree in the C++ (core/ and the binding's wasm/*.cpp).
  const std::regex spelled(R"(3\.14159|M_PI\b|acos\s*\(\s*-\s*1(\.0*)?\s*\)|\b180(\.0*)?\s*/\s*(apsis::)?kPi|kPi\s*/\s*180|2(\.0*)?\s*\*\s*(apsis::)?kPi)");
  std::vector<fs::path> files = filesUnder(kCore, true);
  for (const auto& f : filesUnder(fs::path(APSIS_SOURCE_DIR) / "wasm", false)) files.push_back(f);
  ASSERT_GT(files.size(), 60u);
  for (const auto& f : files) {
    if (f == kAstro / "angles.hpp") continue;
    const std::string code = codeOnly(readAll(f));
    std::smatch m;
    EXPECT_FALSE(std::regex_search(code, m, spelled)) << f << " spells pi or the degree as " << m.str(0) << ": use core/astro/angles.hpp";
  }
  EXPECT_TRUE(std::regex_search(readAll(kAstro / "angles.hpp"), spelled));  // the one place, which the pattern finds
}

TEST(Layout, NoStreamsOrLocalesInTheWasm) {
  // What goes into the wasm (core/ and wasm/*.cpp) includes no iostream, stringstream, locale or
  // regex header: they link libc++'s stream and locale machinery, tens of KB of wasm. The tests
  // and the native tools may use them. (wasm/wire.cpp's <cstdio> serves the native build only.)
  const std::regex heavy(R"re(#\s*include\s*<(iostream|istream|ostream|sstream|fstream|iomanip|locale|codecvt|regex)>)re");
  std::vector<fs::path> files = filesUnder(kCore, true);
  for (const auto& f : filesUnder(fs::path(APSIS_SOURCE_DIR) / "wasm", false)) files.push_back(f);
  for (const auto& f : files) {
    std::smatch m;
    const std::string text = readAll(f);
    EXPECT_FALSE(std::regex_search(text, m, heavy)) << f << " includes " << m.str(0);
  }
  EXPECT_TRUE(std::regex_search(std::string("#include <sstream>"), heavy));
}

TEST(Layout, EveryProblemIsDefinedInExactlyOneProblemFileAndNowhereElse) {
  ASSERT_FALSE(apsis::problems().empty());
  const std::vector<fs::path> problemFiles = filesUnder(kProblems, false);
  const std::vector<fs::path> all = filesUnder(kCore, true);
  ASSERT_GE(problemFiles.size(), apsis::problems().size());
  for (const auto& p : apsis::problems()) {
    const std::string quoted = "\"" + p.id + "\"";
    int definitions = 0;
    for (const auto& f : problemFiles) {
      const std::string text = readAll(f);
      if (text.find("const ProblemDef") != std::string::npos && text.find(quoted) != std::string::npos) ++definitions;
    }
    EXPECT_EQ(definitions, 1) << p.id << " should be defined in exactly one file of core/catalog/problems/";
    for (const auto& f : all) {
      if (f.parent_path() == kProblems) continue;
      EXPECT_EQ(readAll(f).find(quoted), std::string::npos) << p.id << " appears in " << f << ", outside core/catalog/problems/";
    }
  }
}

TEST(Layout, TheRegistryListsEveryProblemFileOnce) {
  // Counted from the text, not from problems(): the definitions in the problem files, the
  // registry's lines, and every definition of a ProblemDef anywhere in the core.
  const std::regex definition(R"(extern\s+const\s+ProblemDef\s+(k\w+)\s*=)");
  std::vector<std::string> defined;
  for (const auto& f : filesUnder(kCore, true)) {
    const std::string code = codeOnly(readAll(f));
    for (auto it = std::sregex_iterator(code.begin(), code.end(), definition); it != std::sregex_iterator(); ++it) {
      EXPECT_EQ(f.parent_path(), kProblems) << (*it)[1] << " is defined in " << f << ", outside core/catalog/problems/";
      defined.push_back((*it)[1]);
    }
  }
  const std::string registry = codeOnly(readAll(kCatalog / "registry.cpp"));
  const std::regex entry(R"([XS]\((k\w+)\))");
  std::vector<std::string> listed;
  for (auto it = std::sregex_iterator(registry.begin(), registry.end(), entry); it != std::sregex_iterator(); ++it)
    listed.push_back((*it)[1]);
  std::sort(defined.begin(), defined.end());
  std::sort(listed.begin(), listed.end());
  EXPECT_GE(defined.size(), 20u);
  EXPECT_EQ(listed, defined) << "core/catalog/registry.cpp lists each problem file's ProblemDef once";
  EXPECT_EQ(apsis::problems().size(), defined.size());
}

// The conic relations core/astro/conic.hpp names, as a problem file might spell them by hand:
// 1, 1.0 or 1. alike, any spacing, any variable names, std:: or not.
const std::vector<std::pair<const char*, std::regex>>& handWrittenConicRelations() {
  static const std::string one = R"(1(?:\.0*)?(?![\w.]))", two = R"(2(?:\.0*)?(?![\w.]))";
  static const std::string ecc = R"((?:\w+\.)?(?:e\d?|ecc\w*)(?!\w))";  // e, e1, k.e, ecc: not a stage number k
  static const std::vector<std::pair<const char*, std::regex>> relations = {
      {"(1 - e)(1 + e), a(1 ± e), p/(1 ± e): a factor (1 ± e)", std::regex(R"(\(\s*)" + one + R"(\s*[-+]\s*\w+\s*\))")},
      {"(e - 1)(e + 1): a factor (e ± 1)", std::regex(R"(\(\s*)" + ecc + R"(\s*[-+]\s*)" + one + R"(\s*\))")},
      {"1 - e*e or 1 + D*D", std::regex(one + R"(\s*[-+]\s*(\w+)\s*\*\s*\1(?!\w))")},
      {"e*e - 1", std::regex(R"((\w+)\s*\*\s*\1\s*-\s*)" + one)},
      {"1 - pow(e, 2)", std::regex(one + R"(\s*[-+]\s*(?:std::)?pow\s*\()")},
      {"the period 2 pi sqrt(a^3/mu) or 2 pi / n", std::regex(R"(kTwoPi\s*[*/])")},
      {"a mean motion sqrt(mu / a^3) or its inverse", std::regex(R"(sqrt\s*\(\s*\(?\s*(\w+)\s*\*\s*\1\s*\*\s*\1|sqrt\s*\([^;()]*/\s*\(\s*(\w+)\s*\*\s*\2\s*\*\s*\2)")},
      {"vis-viva 2/r - 1/a", std::regex(two + R"(\s*/\s*\w+\s*-\s*)" + one + R"(\s*/)")},
      {"the energy -mu/2a", std::regex(R"(-\s*\w*mu\w*\s*/\s*\(\s*)" + two + R"(\s*\*)")},
      {"the asymptote acos(-1/e)", std::regex(R"(acosd?\s*\(\s*-\s*)" + one + R"(\s*/)")},
  };
  return relations;
}

TEST(Layout, TheConicGrepCatchesEachSpelling) {
  // Each hand-written spelling below is caught by some pattern, and the conic.hpp calls that
  // replace them by none, so the next test can fail.
  const char* const caught[] = {
      "p = a * (1.0 - e) * (1.0 + e);", "x = 1 - e*e;", "x = 1.0-ecc * ecc;", "r = p / (1+e);", "r = a*(1. - e);",
      "b = a * std::sqrt((e - 1) * (e + 1));", "x = e * e - 1;", "y = 1 - std::pow(e, 2);", "T = kTwoPi / n;",
      "T = kTwoPi * std::sqrt(a / mu) * a;", "n = std::sqrt(mu / (p * p * p));", "t = M * std::sqrt(p * p * p / mu);",
      "r = 0.5 * p * (1.0 + D * D);", "v = std::sqrt(mu * (2.0 / r - 1.0 / a));", "E = -mu / (2.0 * a);",
      "nu = acosd(-1.0 / e);", "nu = std::acos(-1 / e);"};
  for (const char* text : caught) {
    bool found = false;
    for (const auto& [name, re] : handWrittenConicRelations()) found = found || std::regex_search(std::string(text), re);
    EXPECT_TRUE(found) << "the grep misses " << text;
  }
  const char* const clean[] = {"p = semiLatusRectum(a, e);", "r = radiusFromParabolic(p, D);", "x = 1.0 + e * cosNu;",
                               "nu = asymptoteAnomaly(e) * kRad;", "T = orbitalPeriod(a, mu);", "y = 10 - x;",
                               "say(\"stage #\", {double(k + 1)});"};
  for (const char* text : clean)
    for (const auto& [name, re] : handWrittenConicRelations())
      EXPECT_FALSE(std::regex_search(std::string(text), re)) << name << " catches the clean " << text;
}

TEST(Layout, NoProblemFileWritesAConicRelationByHand) {
  const std::vector<fs::path> files = filesUnder(kProblems, false);
  ASSERT_GT(files.size(), 20u);
  for (const auto& f : files) {
    const std::string code = codeOnly(readAll(f));
    for (const auto& [name, re] : handWrittenConicRelations()) {
      std::smatch m;
      EXPECT_FALSE(std::regex_search(code, m, re)) << f.filename() << " writes " << name << " by hand (" << m.str(0) << "): use core/astro/conic.hpp";
    }
  }
}

}  // namespace

// Modules depend downward only: every #include "pvr/..." of the library and the
// programs against the one table in src/modules.txt.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "test_support.hpp"

namespace pvr {
namespace {

namespace fs = std::filesystem;
using ModuleTable = std::map<std::string, std::set<std::string>>;  // module -> what it may include

ModuleTable read_table(const fs::path& path) {
  ModuleTable table;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::string module;
    if (!(fields >> module)) continue;
    auto& allowed = table[module];
    for (std::string m; fields >> m;) allowed.insert(m);
  }
  return table;
}

// Whether module `target` is `module` or one of its folders ("irregular/sweep" of "irregular").
bool within(const std::string& target, const std::string& module) {
  return target == module || target.rfind(module + "/", 0) == 0;
}

// Each violation as "FILE:LINE: includes pvr/M/... (MODULE may include ...)". A
// file's module is its folder ("irregular/sweep" for src/irregular/sweep/x.cpp),
// which must be listed; it may include its own folder and those below it, and
// the modules (and their folders) its row lists.
std::vector<std::string> violations(const fs::path& root, const ModuleTable& table) {
  static const std::regex include(R"(^\s*#\s*include\s*"pvr/([a-z_/]+)/[^/"]+")");
  std::vector<std::string> found;
  for (const fs::path& tree : {root / "src", root / "include" / "pvr"}) {
    for (const auto& entry : fs::recursive_directory_iterator(tree)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
      const std::string module = fs::relative(entry.path().parent_path(), tree).generic_string();
      const std::string where = fs::relative(entry.path(), root).string();
      const auto row = table.find(module);
      if (row == table.end()) {
        found.push_back(where + ": module '" + module + "' is not in the table");
        continue;
      }
      std::ifstream in(entry.path());
      int number = 0;
      for (std::string line; std::getline(in, line);) {
        ++number;
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        const std::string target = m[1];
        const bool allowed =
            within(target, module) || std::any_of(row->second.begin(), row->second.end(),
                                                  [&](const std::string& a) { return within(target, a); });
        if (allowed) continue;
        found.push_back(where + ":" + std::to_string(number) + ": includes pvr/" + target + "/, above " + module);
      }
    }
  }
  return found;
}

TEST(ModuleOrder, EveryIncludeGoesDown) {
  const fs::path root = PVR_SOURCE_DIR;
  const ModuleTable table = read_table(root / "src" / "modules.txt");
  ASSERT_GE(table.size(), 8u);
  EXPECT_TRUE(table.at("pipeline").count("regular") == 0) << "the pipeline knows no renderer";
  const auto found = violations(root, table);
  for (const auto& v : found) ADD_FAILURE() << v;
}

TEST(ModuleOrder, TheCheckFindsAnUpwardInclude) {
  test::TempDir dir;
  const fs::path root = dir.path();
  fs::create_directories(root / "src" / "core");
  fs::create_directories(root / "src" / "pipeline");
  fs::create_directories(root / "include" / "pvr" / "core");
  std::ofstream(root / "src" / "core" / "a.cpp")
      << "#include \"pvr/core/a.hpp\"\n#include \"pvr/regular/ray_caster.hpp\"\n";
  std::ofstream(root / "src" / "pipeline" / "b.cpp")
      << "#include \"pvr/core/a.hpp\"\n  #  include \"pvr/regular/x.hpp\"\n";
  std::ofstream(root / "include" / "pvr" / "core" / "a.hpp") << "#include <vector>\n";
  fs::create_directories(root / "src" / "stray");
  std::ofstream(root / "src" / "stray" / "c.cpp") << "\n";
  const ModuleTable table = {{"core", {}}, {"pipeline", {"core"}}};
  const auto found = violations(root, table);
  ASSERT_EQ(found.size(), 3u);
  std::set<std::string> sorted(found.begin(), found.end());
  EXPECT_EQ(*sorted.begin(), "src/core/a.cpp:2: includes pvr/regular/, above core");
  EXPECT_EQ(*std::next(sorted.begin()), "src/pipeline/b.cpp:2: includes pvr/regular/, above pipeline");
  EXPECT_EQ(*sorted.rbegin(), "src/stray/c.cpp: module 'stray' is not in the table");
}

// Folders of a module are modules of their own, in their own order.
TEST(ModuleOrder, FoldersOfAModuleFollowTheirRows) {
  test::TempDir dir;
  const fs::path root = dir.path();
  fs::create_directories(root / "src" / "m" / "low");
  fs::create_directories(root / "src" / "m" / "high");
  fs::create_directories(root / "src" / "m" / "stray");
  fs::create_directories(root / "include" / "pvr" / "m");
  std::ofstream(root / "src" / "m" / "job.cpp") << "#include \"pvr/m/high/h.hpp\"\n#include \"pvr/m/low/l.hpp\"\n";
  std::ofstream(root / "src" / "m" / "high" / "h.cpp") << "#include \"pvr/m/low/l.hpp\"\n#include \"pvr/core/c.hpp\"\n";
  std::ofstream(root / "src" / "m" / "low" / "l.cpp") << "#include \"pvr/m/high/h.hpp\"\n#include \"pvr/m/job.hpp\"\n";
  std::ofstream(root / "src" / "m" / "stray" / "s.cpp") << "\n";
  const ModuleTable table = {{"core", {}}, {"m", {"core"}}, {"m/low", {"core"}}, {"m/high", {"core", "m/low"}}};
  const auto found = violations(root, table);
  const std::set<std::string> sorted(found.begin(), found.end());
  EXPECT_EQ(sorted, (std::set<std::string>{"src/m/low/l.cpp:1: includes pvr/m/high/, above m/low",
                                           "src/m/low/l.cpp:2: includes pvr/m/, above m/low",
                                           "src/m/stray/s.cpp: module 'm/stray' is not in the table"}));
}

}  // namespace
}  // namespace pvr

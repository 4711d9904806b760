#include "pvr/io/json_file.hpp"

#include <fstream>

#include "pvr/core/error.hpp"

namespace pvr {

void write_json_file(const std::string& path, const nlohmann::json& doc) {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot write stats file");
  out << doc.dump(2) << '\n';
  if (!out.flush()) throw Error(path + ": write failed");
}

}  // namespace pvr

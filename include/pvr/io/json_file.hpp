#pragma once
// Statistics files: a JSON document written indented, or an Error naming the path.
#include <string>

#include <nlohmann/json.hpp>

namespace pvr {

void write_json_file(const std::string& path, const nlohmann::json& doc);

}  // namespace pvr

#pragma once
// Whole-token number parsing for headers, lists and arguments: a token is a
// number only if all of it is (no trailing junk), and reals must be finite.
#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

namespace pvr {

std::optional<double> parse_finite_real(std::string_view token);
std::optional<long long> parse_integer(std::string_view token);

// "X,Y,Z": three finite reals, commas between, blanks around each allowed; nullopt otherwise.
std::optional<glm::dvec3> parse_vector3(std::string_view text);

// A real for a message: the shortest text that reads back as the same double (1e+300, 0.25).
std::string format_real(double v);

}  // namespace pvr

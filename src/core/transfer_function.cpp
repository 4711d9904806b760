#include "pvr/core/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"

namespace pvr {
namespace {

std::string describe_point(std::size_t index) { return "control point " + std::to_string(index + 1); }

// Parses one number; returns false for anything that is not entirely a finite number.
bool parse_number(const std::string& token, double& out) {
  const auto v = parse_finite_real(token);
  if (v) out = *v;
  return v.has_value();
}

ControlPoint point_from_numbers(const double* v) { return ControlPoint{v[0], glm::dvec3(v[1], v[2], v[3]), v[4]}; }

}  // namespace

TransferFunction::TransferFunction(std::vector<ControlPoint> points, const std::string& source)
    : points_(std::move(points)) {
  if (points_.empty()) throw input_error(source, "no control points, expected lines 'scalar r g b opacity'");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const ControlPoint& p = points_[i];
    const double components[] = {p.colour.r, p.colour.g, p.colour.b, p.opacity};
    for (double c : components) {
      if (!std::isfinite(c) || c < 0.0 || c > 1.0) {
        throw input_error(source,
                          describe_point(i) + ": colour and opacity must be in [0,1], found " + std::to_string(c));
      }
    }
    if (!std::isfinite(p.scalar)) throw input_error(source, describe_point(i) + ": scalar is not finite");
    if (i > 0 && !std::isfinite(p.scalar - points_.front().scalar)) {
      // Interpolation and tables divide by the span: it must be a finite number.
      throw input_error(source, describe_point(i) + ": the scalars from " + format_real(points_.front().scalar) +
                                    " to " + format_real(p.scalar) + " span more than the largest double");
    }
    if (i > 0 && p.scalar < points_[i - 1].scalar) {
      throw input_error(source, describe_point(i) + ": scalar " + std::to_string(p.scalar) +
                                    " is smaller than the previous " + std::to_string(points_[i - 1].scalar) +
                                    ", expected non-decreasing scalars");
    }
  }
}

TransferFunction TransferFunction::parse_text(std::string_view text, const std::string& source) {
  std::vector<ControlPoint> points;
  std::istringstream in{std::string(text)};
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string t; fields >> t;) tokens.push_back(t);
    if (tokens.empty()) continue;
    if (tokens.size() != 5) {
      throw input_error_at_line(
          source, line_number,
          "expected 5 numbers 'scalar r g b opacity', found " + std::to_string(tokens.size()) + " fields");
    }
    double v[5];
    for (int k = 0; k < 5; ++k) {
      if (!parse_number(tokens[k], v[k])) {
        throw input_error_at_line(source, line_number, "expected a finite number, found '" + tokens[k] + "'");
      }
    }
    for (int k = 1; k < 5; ++k) {
      if (v[k] < 0.0 || v[k] > 1.0) {
        throw input_error_at_line(source, line_number,
                                  "colour and opacity must be in [0,1], found '" + tokens[k] + "'");
      }
    }
    if (!points.empty() && v[0] < points.back().scalar) {
      throw input_error_at_line(source, line_number, "scalar " + tokens[0] + " is smaller than the previous line's");
    }
    points.push_back(point_from_numbers(v));
  }
  return TransferFunction(std::move(points), source);
}

TransferFunction TransferFunction::read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw input_error(path, "is a directory, expected a transfer function file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(path, "cannot open transfer function file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_text(text.str(), path);
}

const FormatRegistry<TransferFunction>& transfer_function_formats() {
  static const FormatRegistry<TransferFunction> registry(
      "transfer function",
      {
          {"inline list",
           {},
           "\"{s r g b o} ...\": groups of five numbers, scalar, colour, opacity",
           0,
           [](const std::string& spec, const std::string&) { return TransferFunction::parse_list(spec, "--tf list"); },
           [](const std::string& spec) { return spec.find('{') != std::string::npos; },
           {}},
          {"transfer function file",
           {},
           "lines 'scalar r g b opacity', '#' comments (e.g. data/tf/neghip.tf)",
           0,
           [](const std::string& path, const std::string&) { return TransferFunction::read_file(path); },
           {},
           {}},
      });
  return registry;
}

TransferFunction load_transfer_function(const std::string& spec) { return transfer_function_formats().read(spec); }

TransferFunction TransferFunction::parse_list(std::string_view list, const std::string& source) {
  // Braces only group; a flat run of numbers, five per point, is what matters.
  std::string flat(list);
  std::replace(flat.begin(), flat.end(), '{', ' ');
  std::replace(flat.begin(), flat.end(), '}', ' ');
  std::istringstream in(flat);
  std::vector<double> numbers;
  for (std::string t; in >> t;) {
    double v;
    if (!parse_number(t, v)) throw input_error(source, "expected a finite number, found '" + t + "'");
    numbers.push_back(v);
  }
  if (numbers.size() % 5 != 0) {
    throw input_error(source, "expected groups of 5 numbers 'scalar r g b opacity', found " +
                                  std::to_string(numbers.size()) + " numbers");
  }
  std::vector<ControlPoint> points;
  for (std::size_t i = 0; i < numbers.size(); i += 5) points.push_back(point_from_numbers(&numbers[i]));
  return TransferFunction(std::move(points), source);
}

ColourOpacity TransferFunction::evaluate(double scalar) const {
  const auto& p = points_;
  // Written so that NaN takes the first point: no comparison below may fail for it.
  if (!(scalar > p.front().scalar)) return {p.front().colour, p.front().opacity};
  if (scalar >= p.back().scalar) return {p.back().colour, p.back().opacity};
  // First point strictly greater than scalar; its predecessor is <= scalar.
  auto hi = std::upper_bound(p.begin(), p.end(), scalar, [](double s, const ControlPoint& c) { return s < c.scalar; });
  auto lo = hi - 1;
  const double w = (scalar - lo->scalar) / (hi->scalar - lo->scalar);
  return {glm::mix(lo->colour, hi->colour, w), lo->opacity + (hi->opacity - lo->opacity) * w};
}

bool TransferFunction::opacity_nonzero_in(double lo, double hi) const {
  if (hi < lo) std::swap(lo, hi);
  // Opacity is linear between control points, so on any sub-interval it is zero
  // everywhere exactly when it is zero at the sub-interval's ends and at the
  // control points inside it.
  if (evaluate(lo).opacity > 0.0 || evaluate(hi).opacity > 0.0) return true;
  for (const ControlPoint& c : points_) {
    if (c.scalar > lo && c.scalar < hi && c.opacity > 0.0) return true;
  }
  return false;
}

std::string TransferFunction::to_text() const {
  std::ostringstream out;
  out.precision(17);
  out << "# scalar r g b opacity\n";
  for (const auto& c : points_)
    out << c.scalar << ' ' << c.colour.r << ' ' << c.colour.g << ' ' << c.colour.b << ' ' << c.opacity << '\n';
  return out.str();
}

std::string TransferFunction::to_list() const {
  std::ostringstream out;
  out.precision(17);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const auto& c = points_[i];
    out << (i ? " " : "") << '{' << c.scalar << ' ' << c.colour.r << ' ' << c.colour.g << ' ' << c.colour.b << ' '
        << c.opacity << '}';
  }
  return out.str();
}

}  // namespace pvr

// A minimal SVG writer: shapes in picture coordinates (pixels, y down), text escaped.
#pragma once

#include <string>

#include "tava/map/voxel_map.hpp"

namespace tava {

// "#rrggbb" for a colour.
std::string to_hex(const Rgb& colour);

class SvgDocument {
 public:
  SvgDocument(double width, double height);

  void rect(double x, double y, double width, double height, const std::string& fill,
            const std::string& extra = "");
  void circle(double cx, double cy, double radius, const std::string& fill,
              const std::string& extra = "");
  void line(double x1, double y1, double x2, double y2, const std::string& stroke,
            double stroke_width, const std::string& extra = "");
  // `points` is an SVG points list, "x1,y1 x2,y2 ...".
  void polygon(const std::string& points, const std::string& fill, const std::string& extra = "");
  void text(double x, double y, const std::string& content, double font_size,
            const std::string& extra = "");
  // Raw markup, for what the helpers above do not cover (gradients, groups).
  void raw(const std::string& markup);

  std::string str() const;

 private:
  double width_;
  double height_;
  std::string body_;
};

// Escapes &, <, >, " and ' for use in SVG text and attributes.
std::string escape_xml(const std::string& text);

}  // namespace tava

#include "tava/render/svg.hpp"

#include <fmt/format.h>

namespace tava {

std::string to_hex(const Rgb& colour) {
  return fmt::format("#{:02x}{:02x}{:02x}", colour[0], colour[1], colour[2]);
}

std::string escape_xml(const std::string& text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&apos;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

SvgDocument::SvgDocument(double width, double height) : width_(width), height_(height) {}

void SvgDocument::rect(double x, double y, double width, double height, const std::string& fill,
                       const std::string& extra) {
  body_ +=
      fmt::format(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="{}" {}/>)", x,
                  y, width, height, fill, extra);
  body_ += '\n';
}

void SvgDocument::circle(double cx, double cy, double radius, const std::string& fill,
                         const std::string& extra) {
  body_ += fmt::format(R"(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" fill="{}" {}/>)", cx, cy,
                       radius, fill, extra);
  body_ += '\n';
}

void SvgDocument::line(double x1, double y1, double x2, double y2, const std::string& stroke,
                       double stroke_width, const std::string& extra) {
  body_ += fmt::format(
      R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="{}" stroke-width="{:.2f}" {}/>)",
      x1, y1, x2, y2, stroke, stroke_width, extra);
  body_ += '\n';
}

void SvgDocument::polygon(const std::string& points, const std::string& fill,
                          const std::string& extra) {
  body_ += fmt::format(R"(<polygon points="{}" fill="{}" {}/>)", points, fill, extra);
  body_ += '\n';
}

void SvgDocument::text(double x, double y, const std::string& content, double font_size,
                       const std::string& extra) {
  body_ += fmt::format(R"(<text x="{:.2f}" y="{:.2f}" font-size="{:.1f}" {}>{}</text>)", x, y,
                       font_size, extra, escape_xml(content));
  body_ += '\n';
}

void SvgDocument::raw(const std::string& markup) {
  body_ += markup;
  body_ += '\n';
}

std::string SvgDocument::str() const {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{2}</svg>\n",
      width_, height_, body_);
}

}  // namespace tava

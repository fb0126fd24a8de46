#include "voc_annotation.hpp"

#include <cmath>
#include <cstdio>

namespace icub::datasets {
namespace {

// The names written here are folder and file names of the tree: no markup characters, but
// escape anyway so a file stays well-formed whatever a catalogue calls an object.
std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string element(const std::string& indent, const std::string& name, const std::string& value) {
  return indent + "<" + name + ">" + escaped(value) + "</" + name + ">\n";
}

std::string fixed6(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f", value);
  return buffer;
}

}  // namespace

std::string voc_annotation_xml(const VocAnnotation& a) {
  const long xmin = std::lround(a.box.x), ymin = std::lround(a.box.y);
  const long xmax = std::lround(a.box.x + a.box.width), ymax = std::lround(a.box.y + a.box.height);
  const bool truncated = xmin <= 0 || ymin <= 0 || xmax >= a.size.width || ymax >= a.size.height;
  std::string xml = "<annotation>\n";
  xml += element("  ", "folder", a.folder);
  xml += element("  ", "filename", a.filename);
  xml += "  <size>\n";
  xml += element("    ", "width", std::to_string(a.size.width));
  xml += element("    ", "height", std::to_string(a.size.height));
  xml += element("    ", "depth", "3");
  xml += "  </size>\n";
  xml += element("  ", "imgtstamp", fixed6(a.image_time));
  xml += element("  ", "day", a.day);
  xml += element("  ", "camera", a.camera);
  xml += "  <object>\n";
  xml += element("    ", "name", a.object);
  xml += element("    ", "category", a.category);
  xml += element("    ", "pose", a.set);
  xml += element("    ", "truncated", truncated ? "1" : "0");
  xml += element("    ", "difficult", "0");
  xml += element("    ", "bbtstamp", fixed6(a.box_time));
  xml += element("    ", "xcentroid", std::to_string(std::lround(a.centroid.x)));
  xml += element("    ", "ycentroid", std::to_string(std::lround(a.centroid.y)));
  xml += element("    ", "blobpixels", std::to_string(a.blob_pixels));
  xml += "    <bndbox>\n";
  xml += element("      ", "xmin", std::to_string(xmin));
  xml += element("      ", "ymin", std::to_string(ymin));
  xml += element("      ", "xmax", std::to_string(xmax));
  xml += element("      ", "ymax", std::to_string(ymax));
  xml += "    </bndbox>\n";
  xml += "  </object>\n";
  xml += "</annotation>\n";
  return xml;
}

}  // namespace icub::datasets

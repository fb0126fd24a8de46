#include "voc_annotation.hpp"

#include <cmath>
#include <cstdio>

#include "common/xml_escape.hpp"

namespace icub::datasets {
namespace {

std::string element(const std::string& indent, const std::string& name, const std::string& value) {
  return indent + "<" + name + ">" + xml_escape(value) + "</" + name + ">\n";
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

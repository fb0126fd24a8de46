// The detection release: Annotations/<id>.xml (one Pascal-VOC box per image), the image each
// one is of, Images/<id>.jpg, and the ImageSets lists of ids that the detection loaders read.
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "release_check/bounded_lines.hpp"
#include "release_check/release_context.hpp"
#include "release_check/small_xml.hpp"

namespace icub::datasets::release_check {
namespace {

// Far more than any real list (a few hundred thousand ids); a bound on the time spent.
constexpr int kMaxImageSetLines = 10'000'000;
constexpr int kMaxImageSetDepth = 4;

class AnnotationCheck {
 public:
  AnnotationCheck(Context& context, const fs::path& path) : context_(context), path_(path) {}

  // The element at `where` ("object/bndbox/xmin") below `parent`, or null (reported missing).
  const XmlElement* required(const XmlElement& parent, std::string_view prefix,
                             std::string_view name) {
    if (const XmlElement* element = parent.child(name)) return element;
    missing(parent, prefix, name);
    return nullptr;
  }
  void missing(const XmlElement& parent, std::string_view prefix, std::string_view name) {
    context_.deviation(path_, parent.line, "annotation.missing_field",
                       std::string("no <") + where(prefix, name) + ">");
  }
  void wrong(const XmlElement& element, std::string_view prefix, const std::string& message) {
    context_.deviation(path_, element.line, "annotation.field",
                       std::string("<") + where(prefix, element.name) + "> " + message);
  }
  // An integer element; nullopt when missing or not an integer (both reported).
  std::optional<int> integer(const XmlElement& parent, std::string_view prefix,
                             std::string_view name) {
    const XmlElement* element = required(parent, prefix, name);
    if (!element) return std::nullopt;
    const std::optional<int> value = parse_int(element->text);
    if (!value) wrong(*element, prefix, "'" + element->text + "' is not an integer");
    return value;
  }
  // An optional element that, when present, must read `expected`.
  void optional_equal(const XmlElement& parent, std::string_view prefix, std::string_view name,
                      const std::string& expected) {
    const XmlElement* element = parent.child(name);
    if (element && element->text != expected)
      wrong(*element, prefix, "'" + element->text + "' is not " + expected);
  }

  Context& context() { return context_; }
  const fs::path& path() const { return path_; }

 private:
  static std::string where(std::string_view prefix, std::string_view name) {
    return prefix.empty() ? std::string(name) : std::string(prefix) + "/" + std::string(name);
  }

  Context& context_;
  const fs::path& path_;
};

void check_size(AnnotationCheck& check, const XmlElement& root) {
  const XmlElement* size = check.required(root, "", "size");
  if (!size) return;
  const struct {
    const char* name;
    int expected;
  } dimensions[] = {{"width", kImageWidth}, {"height", kImageHeight}, {"depth", 3}};
  for (const auto& dimension : dimensions) {
    const std::optional<int> value = check.integer(*size, "size", dimension.name);
    if (value && *value != dimension.expected)
      check.wrong(*size->child(dimension.name), "size",
                  std::to_string(*value) + ", not " + std::to_string(dimension.expected));
  }
}

void check_object(AnnotationCheck& check, const XmlElement& object, const DayFolder& day) {
  if (const XmlElement* name = check.required(object, "object", "name");
      name && name->text != day.object)
    check.wrong(*name, "object",
                "'" + name->text + "' is not the object " + day.object +
                    " (the detection loaders' classes are the objects)");
  check.optional_equal(object, "object", "category", day.category);
  check.optional_equal(object, "object", "pose", day.set);
  // The loaders skip an object without <difficult>, leaving its image without a box.
  if (const std::optional<int> difficult = check.integer(object, "object", "difficult");
      difficult && *difficult != 0 && *difficult != 1)
    check.wrong(*object.child("difficult"), "object", "is neither 0 nor 1");
  const XmlElement* box = check.required(object, "object", "bndbox");
  if (!box) return;
  const std::optional<int> xmin = check.integer(*box, "object/bndbox", "xmin");
  const std::optional<int> ymin = check.integer(*box, "object/bndbox", "ymin");
  const std::optional<int> xmax = check.integer(*box, "object/bndbox", "xmax");
  const std::optional<int> ymax = check.integer(*box, "object/bndbox", "ymax");
  if (!xmin || !ymin || !xmax || !ymax) return;
  if (*xmin < 0 || *ymin < 0 || *xmin >= *xmax || *ymin >= *ymax || *xmax > kImageWidth ||
      *ymax > kImageHeight)
    check.context().deviation(check.path(), box->line, "annotation.box",
                              "the box (" + std::to_string(*xmin) + ", " + std::to_string(*ymin) +
                                  ") – (" + std::to_string(*xmax) + ", " + std::to_string(*ymax) +
                                  ") is not a non-empty box inside the 640×480 image");
}

void check_annotation_file(Context& context, const fs::path& path, const DayFolder& day,
                           const std::string& eye, bool images_present) {
  ++context.counts().annotations;
  std::error_code error;
  const std::uintmax_t bytes = fs::file_size(path, error);
  if (error) {
    context.deviation(path, 0, "file.unreadable", "cannot read it: " + error.message());
    return;
  }
  if (bytes > kMaxXmlBytes) {
    context.deviation(path, 0, "file.too_large",
                      std::to_string(bytes) + " bytes: an annotation is well under " +
                          std::to_string(kMaxXmlBytes));
    return;
  }
  std::optional<std::ifstream> in = open_text(context, path);
  if (!in) return;
  std::stringstream text;
  text << in->rdbuf();
  const XmlDocument document = parse_xml(text.str());
  if (!document.root) {
    context.deviation(path, document.error_line, "annotation.xml",
                      "not well-formed XML: " + document.error);
    return;
  }
  const XmlElement& root = *document.root;
  if (root.name != "annotation") {
    context.deviation(path, root.line, "annotation.xml",
                      "the root element is <" + root.name + ">, not <annotation>");
    return;
  }
  AnnotationCheck check(context, path);
  const std::string stem = path.stem().string();
  if (const XmlElement* filename = check.required(root, "", "filename");
      filename && filename->text != stem && filename->text != stem + ".jpg")
    check.wrong(*filename, "", "'" + filename->text + "' is not this file's frame " + stem);
  check_size(check, root);
  if (const XmlElement* stamp = check.required(root, "", "imgtstamp")) {
    const std::optional<double> value = parse_decimal(stamp->text);
    if (!value || !std::isfinite(*value))
      check.wrong(*stamp, "", "'" + stamp->text + "' is not a time stamp in seconds");
  }
  if (const XmlElement* day_element = check.required(root, "", "day");
      day_element && day_element->text != day.day)
    check.wrong(*day_element, "", "'" + day_element->text + "' is not its folder's " + day.day);
  check.optional_equal(root, "", "folder",
                       day.category + "/" + day.object + "/" + day.set + "/" + day.day + "/" + eye);
  check.optional_equal(root, "", "camera", eye);
  const std::size_t objects = root.count("object");
  if (objects != 1) {
    context.deviation(path, root.line, "annotation.object_count",
                      std::to_string(objects) + " <object> elements, not one");
  }
  if (const XmlElement* object = root.child("object")) check_object(check, *object, day);

  if (!images_present) return;  // reported once for the tree
  const fs::path image = context.root() / "Images" / day.category / day.object / day.set / day.day /
                         eye / (stem + ".jpg");
  if (!context.is_file_inside(image))
    context.deviation(
        path, 0, "annotation.no_image",
        "no " + context.relative(image) + " (the detection loaders read the image there)");
}

bool is_frame_id(std::string_view id) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (parts.size() < 7) {
    const std::size_t slash = id.find('/', start);
    parts.push_back(id.substr(start, slash == std::string_view::npos ? id.npos : slash - start));
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  return parts.size() == 6 && part_of_category(parts[0]) != 0 &&
         is_object_name(parts[1], parts[0]) && is_set_name(parts[2]) &&
         day_number(parts[3]).has_value() && is_eye_name(parts[4]) && is_frame_name(parts[5], "");
}

void check_image_set_file(Context& context, const fs::path& path, bool images_present) {
  std::optional<std::ifstream> in = open_text(context, path);
  if (!in) return;
  BoundedLineReader reader(*in, kReleaseMaxLineBytes);
  std::string id;
  while (next_line(context, path, reader, id, kMaxImageSetLines, "imagesets.too_many_lines")) {
    const int n = reader.number();
    ++context.counts().image_set_ids;
    if (!is_frame_id(id)) {
      context.deviation(path, n, "imagesets.id",
                        std::string("'") + id.substr(0, 200) +
                            "' is not an id <category>/<category><N>/<SET>/day<D>/<eye>/"
                            "<8 digits>");
      continue;
    }
    if (!context.is_file_inside(context.root() / "Annotations" / (id + ".xml")))
      context.deviation(path, n, "imagesets.no_annotation", "no Annotations/" + id + ".xml");
    if (images_present && !context.is_file_inside(context.root() / "Images" / (id + ".jpg")))
      context.deviation(path, n, "imagesets.no_image", "no Images/" + id + ".jpg");
  }
}

void check_image_set_folder(Context& context, const fs::path& folder, int depth,
                            bool images_present) {
  const auto entries = context.list(folder);
  if (!entries) return;
  for (const Entry& entry : *entries) {
    if (entry.directory && depth < kMaxImageSetDepth) {
      check_image_set_folder(context, entry.path, depth + 1, images_present);
    } else if (entry.regular && entry.path.extension() == ".txt") {
      check_image_set_file(context, entry.path, images_present);
    } else {
      context.deviation(entry.path, 0, "tree.unexpected_entry",
                        entry.directory ? "a folder nested too deep for the ImageSets lists"
                                        : "not a list of ids (*.txt)");
    }
  }
}

}  // namespace

void check_annotation_day(Context& context, const DayFolder& day, bool images_present) {
  const auto entries = context.list(day.path);
  if (!entries) return;
  bool any_eye = false;
  for (const Entry& entry : *entries) {
    if (!entry.directory || !is_eye_name(entry.name)) {
      context.deviation(entry.path, 0, "tree.unexpected_entry",
                        std::string(entry.directory ? "a folder" : "a file") +
                            " where left/ (or right/) is expected");
      continue;
    }
    any_eye = true;
    const auto files = context.list(entry.path);
    if (!files) continue;
    for (const Entry& file : *files) {
      if (!file.regular) {
        context.deviation(file.path, 0, "tree.unexpected_entry", "not an annotation file");
      } else if (!is_frame_name(file.name, ".xml")) {
        context.deviation(file.path, 0, "annotation.name",
                          "'" + file.name + "' is not an annotation name (8 digits and .xml)");
      } else {
        check_annotation_file(context, file.path, day, entry.name, images_present);
      }
    }
  }
  if (!any_eye) context.deviation(day.path, 0, "eye.missing", "neither a left nor a right folder");
}

void check_image_sets(Context& context, const fs::path& top, bool images_present) {
  check_image_set_folder(context, top, 1, images_present);
}

}  // namespace icub::datasets::release_check

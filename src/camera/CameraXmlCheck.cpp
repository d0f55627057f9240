// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/camera/CameraXmlCheck.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <vservo/core/DecimalNumber.h>
#include <vservo/core/TextInput.h>
#include <vservo/core/ValidRange.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

constexpr const char *kWithDistortion = "perspectiveProjWithDistortion";
constexpr const char *kWithoutDistortion = "perspectiveProjWithoutDistortion";
// A camera file is a few hundred bytes; anything far larger is not one.
constexpr std::uintmax_t kMaxCameraFileBytes = 1 << 20;

struct DocumentFree {
  void operator()(xmlDoc *doc) const { xmlFreeDoc(doc); }
};
struct ContextFree {
  void operator()(xmlParserCtxt *context) const { xmlFreeParserCtxt(context); }
};

std::string name_of(const xmlNode *node) { return reinterpret_cast<const char *>(node->name); }

bool is_xml_blank(const std::string &text)
{
  return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

std::string content_of(const xmlNode *node)
{
  xmlChar *content = xmlNodeGetContent(node);
  std::string text = content ? reinterpret_cast<const char *>(content) : "";
  xmlFree(content);
  // Blanks around an element's text are XML layout, not part of the number.
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
    return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

/// Checks one file; every message is "camera parameters FILE:LINE: ...".
class CameraFileChecker {
public:
  explicit CameraFileChecker(fs::path path) : path_(std::move(path)) {}

  CameraFileContents check()
  {
    const xmlDoc *doc = parse();
    const xmlNode *root = xmlDocGetRootElement(doc);
    if (!root)
      fail(1, "holds no element; expected ViSP's camera XML (<root><camera>...</camera></root>)");
    if (name_of(root) != "root")
      fail(line(root), "the top element is <" + name_of(root) + ">, expected <root> (ViSP's camera XML)");
    CameraFileContents contents;
    std::map<std::string, long> camera_lines;
    for (const xmlNode *camera : children(root, "<root>")) {
      if (name_of(camera) != "camera")
        fail(line(camera), "unknown element <" + name_of(camera) + "> in <root>; expected <camera>");
      contents.cameras.push_back(check_camera(camera));
      const std::string &name = contents.cameras.back().name;
      if (const auto [it, added] = camera_lines.emplace(name, line(camera)); !added)
        fail(line(camera), "a second camera named '" + name + "' (the first on line " + std::to_string(it->second) +
                               ")");
    }
    if (contents.cameras.empty())
      fail(line(root), "<root> holds no <camera>");
    return contents;
  }

private:
  [[noreturn]] void fail(long line, const std::string &what) const
  {
    throw std::runtime_error("camera parameters " + path_.string() + ":" + std::to_string(line) + ": " + what);
  }

  static long line(const xmlNode *node) { return xmlGetLineNo(node); }

  const xmlDoc *parse()
  {
    std::error_code error;
    const std::uintmax_t size = fs::file_size(path_, error);
    if (!error && size > kMaxCameraFileBytes)
      throw std::runtime_error("camera parameters " + path_.string() + ": " + std::to_string(size) +
                               " bytes, too large for a camera file (at most " + std::to_string(kMaxCameraFileBytes) +
                               "): is it one?");
    std::ifstream in(path_, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    strip_utf8_bom(bytes);
    if (is_xml_blank(bytes))
      throw std::runtime_error("camera parameters " + path_.string() + ": the file is empty; expected ViSP's camera XML");
    if (bytes[bytes.find_first_not_of(" \t\r\n")] != '<')
      fail(1, "not an XML file (it starts " + quoted_excerpt(bytes.substr(0, 20), 20) +
                  "); expected ViSP's camera XML (<?xml ...?><root><camera>...)");
    const std::unique_ptr<xmlParserCtxt, ContextFree> context(xmlNewParserCtxt());
    if (!context)
      throw std::runtime_error("camera parameters " + path_.string() + ": out of memory for the XML parser");
    // No network, no entity expansion into the values, no messages of libxml2's own on stderr.
    document_.reset(xmlCtxtReadMemory(context.get(), bytes.data(), static_cast<int>(bytes.size()),
                                      path_.string().c_str(), nullptr,
                                      XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING));
    const xmlError *problem = xmlCtxtGetLastError(context.get());
    if (!document_ || (problem && problem->level >= XML_ERR_ERROR)) {
      std::string message = problem && problem->message ? problem->message : "unreadable XML";
      while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
      const bool cut_off = problem && (problem->code == XML_ERR_TAG_NOT_FINISHED || problem->code == XML_ERR_DOCUMENT_END ||
                                       problem->code == XML_ERR_LTSLASH_REQUIRED || problem->code == XML_ERR_GT_REQUIRED);
      fail(problem ? problem->line : 1, std::string(cut_off ? "the file ends before its elements are closed (cut off?)"
                                                            : "not well-formed XML") +
                                            " (libxml2: " + message + ")");
    }
    return document_.get();
  }

  /// The element children of `node`; text in it (other than blanks) is refused.
  std::vector<const xmlNode *> children(const xmlNode *node, const std::string &where) const
  {
    std::vector<const xmlNode *> elements;
    for (const xmlNode *child = node->children; child; child = child->next) {
      if (child->type == XML_ELEMENT_NODE)
        elements.push_back(child);
      else if ((child->type == XML_TEXT_NODE || child->type == XML_CDATA_SECTION_NODE) &&
               !is_xml_blank(content_of(child)))
        fail(line(child) > 0 ? line(child) : line(node),
             "text " + quoted_excerpt(content_of(child), 40) + " directly in " + where + "; expected elements");
    }
    return elements;
  }

  /// The element children of `node` by name, each at most once; unknown names refused.
  std::map<std::string, const xmlNode *> fields(const xmlNode *node, const std::string &where,
                                               const std::vector<std::string> &known,
                                               const std::vector<std::string> &repeated = {}) const
  {
    std::map<std::string, const xmlNode *> found;
    for (const xmlNode *child : children(node, where)) {
      const std::string name = name_of(child);
      if (std::find(repeated.begin(), repeated.end(), name) != repeated.end())
        continue;
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        std::string names;
        for (const std::string &k : known)
          names += (names.empty() ? "<" : ", <") + k + ">";
        for (const std::string &k : repeated)
          names += ", <" + k + ">";
        fail(line(child), "unknown element <" + name + "> in " + where + "; expected " + names);
      }
      if (const auto [it, added] = found.emplace(name, child); !added)
        fail(line(child), "a second <" + name + "> in " + where + " (the first on line " +
                              std::to_string(line(it->second)) + ")");
    }
    return found;
  }

  const xmlNode *required(const std::map<std::string, const xmlNode *> &found, const std::string &name,
                          const xmlNode *parent, const std::string &where) const
  {
    const auto it = found.find(name);
    if (it == found.end())
      fail(line(parent), where + " has no <" + name + ">");
    return it->second;
  }

  double decimal(const xmlNode *node, const std::string &where, const ValidRange &range) const
  {
    const std::string text = content_of(node);
    const DecimalNumber number = parse_decimal(text);
    if (!number.value)
      fail(line(node), "<" + name_of(node) + "> of " + where + ": " + number.problem);
    if (!range.contains(*number.value))
      fail(line(node), "<" + name_of(node) + "> of " + where + " is " + text + ", outside " + range.text());
    return *number.value;
  }

  long whole(const xmlNode *node, const std::string &where, const ValidRange &range) const
  {
    const std::string text = content_of(node);
    const WholeNumber number = parse_whole_number(text);
    if (!number.value)
      fail(line(node), "<" + name_of(node) + "> of " + where + ": " + number.problem);
    if (!range.contains(static_cast<double>(*number.value)))
      fail(line(node), "<" + name_of(node) + "> of " + where + " is " + text + ", outside " + range.text());
    return *number.value;
  }

  CameraFileContents::Camera check_camera(const xmlNode *camera) const
  {
    const auto found = fields(camera, "<camera>",
                              {"name", "image_width", "image_height", "subsampling_width", "subsampling_height",
                               "full_width", "full_height", "additional_information"},
                              {"model"});
    CameraFileContents::Camera result;
    result.name = content_of(required(found, "name", camera, "<camera>"));
    if (result.name.empty())
      fail(line(found.at("name")), "<name> of a <camera> is empty");
    const std::string where = "camera '" + result.name + "'";
    std::optional<long> size[2];
    const char *const sides[2] = {"image_width", "image_height"};
    for (int k = 0; k < 2; ++k)
      if (const auto it = found.find(sides[k]); it != found.end())
        size[k] = whole(it->second, where, valid::camera_image_side_px);
    if (size[0].has_value() != size[1].has_value())
      fail(line(camera), where + " has <" + sides[size[0] ? 0 : 1] + "> but no <" + sides[size[0] ? 1 : 0] + ">");
    for (const char *side : {"subsampling_width", "subsampling_height", "full_width", "full_height"})
      if (const auto it = found.find(side); it != found.end())
        whole(it->second, where, {0.0, valid::camera_image_side_px.max, "px"});
    std::map<std::string, long> model_lines;
    for (const xmlNode *model : children(camera, "<camera>")) {
      if (name_of(model) != "model")
        continue;
      const std::string type = check_model(model, where, size[0], size[1]);
      if (const auto [it, added] = model_lines.emplace(type, line(model)); !added)
        fail(line(model), "a second " + type + " <model> in " + where + " (the first on line " +
                              std::to_string(it->second) + ")");
      result.models.push_back(type);
    }
    if (result.models.empty())
      fail(line(camera), where + " has no <model>");
    return result;
  }

  /// Checks a <model>; returns its type.
  std::string check_model(const xmlNode *model, const std::string &camera, std::optional<long> width,
                          std::optional<long> height) const
  {
    const std::string where = "a <model> of " + camera;
    const auto found = fields(model, where, {"type", "px", "py", "u0", "v0", "kud", "kdu"});
    const std::string type = content_of(required(found, "type", model, where));
    if (type != kWithDistortion && type != kWithoutDistortion)
      fail(line(found.at("type")), "<type> of " + where + " is " + quoted_excerpt(type, 60) + "; expected " +
                                       kWithoutDistortion + " or " + kWithDistortion);
    const std::string model_name = "the " + type + " model of " + camera;
    for (const char *focal : {"px", "py"})
      decimal(required(found, focal, model, model_name), model_name, valid::focal_length_px);
    const ValidRange u_range{0.0, width ? static_cast<double>(*width) : valid::camera_image_side_px.max, "px"};
    const ValidRange v_range{0.0, height ? static_cast<double>(*height) : valid::camera_image_side_px.max, "px"};
    decimal(required(found, "u0", model, model_name), model_name + (width ? " (0 to its <image_width>)" : ""), u_range);
    decimal(required(found, "v0", model, model_name), model_name + (height ? " (0 to its <image_height>)" : ""),
            v_range);
    for (const char *k : {"kud", "kdu"}) {
      if (type == kWithDistortion)
        decimal(required(found, k, model, model_name), model_name, valid::radial_distortion);
      else if (found.count(k))
        fail(line(found.at(k)), "<" + std::string(k) + "> in " + model_name + ", which has no distortion: make it " +
                                    kWithDistortion + " or remove it");
    }
    return type;
  }

  fs::path path_;
  std::unique_ptr<xmlDoc, DocumentFree> document_;
};

}  // namespace

CameraFileContents check_camera_file(const fs::path &path) { return CameraFileChecker(path).check(); }

}  // namespace vservo

#include "core/config.hpp"

#include <yaml-cpp/depthguard.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/suggest.hpp"

namespace poroheart {

struct ConfigContext {
  std::string file;
  std::filesystem::path base_dir;
  std::map<std::string, std::set<std::string>> asked;  // node path -> keys asked for there
  std::set<std::string> overridden;                    // paths set with --set
};

namespace {

std::string type_name(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  return "a map";
}

// yaml-cpp accepts a map with the same key twice (lookups see the first, the second is dropped
// without a word) and keys that are lists or maps (which no lookup can name): both are errors.
// Aliases make the document a graph: an alias inside the node it names (&a [1, *a]) is a cycle,
// and aliases of aliases expand exponentially ("billion laughs"); both are bounded here, so that
// neither this walk nor the scene builder's recurses without end or runs for hours.
// `lines`: whether the nodes' marks are lines of `file` (not for a --set value).
constexpr int kMaxDepth = 100;                 // nesting levels (the scene's are fewer than 10)
constexpr std::size_t kMaxValues = 1000000;  // values, aliases expanded

// The dotted path of a node, kept as a chain on the stack: spelled out only for a message.
struct PathPart {
  const PathPart* parent = nullptr;
  const std::string* key = nullptr;  // a map key, or
  std::size_t index = 0;             // a list index
};

std::string spell(const std::string& root, const PathPart* p) {
  std::vector<const PathPart*> chain;
  for (; p; p = p->parent) chain.push_back(p);
  std::string out = root;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    if ((*it)->key)
      out += (out.empty() ? "" : ".") + *(*it)->key;
    else
      out += "[" + std::to_string((*it)->index) + "]";
  }
  return out;
}

struct KeyCheck {
  const std::string& root;  // path of the node checked
  const std::string& file;
  bool lines;
  std::size_t budget = kMaxValues;

  int line_of(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    return m.is_null() || !lines ? 0 : m.line + 1;
  }

  void check(const YAML::Node& node, const PathPart* at, int depth) {
    if (depth > kMaxDepth) {
      const std::string path = spell(root, at);
      throw InputError(at_location(file, line_of(node),
                                   path.substr(0, 60) + (path.size() > 60 ? "..." : "") + ": nested more than " +
                                       std::to_string(kMaxDepth) +
                                       " levels deep (an alias inside the node it names, e.g. &a [1, *a]?)"));
    }
    if (budget-- == 0)
      throw InputError(at_location(file, 0,
                                   "more than " + std::to_string(kMaxValues) +
                                       " values once its aliases are expanded (aliases of aliases of ...?)"));
    if (node.IsMap()) {
      std::set<std::string> seen;
      for (const auto& kv : node) {
        if (!kv.first.IsScalar()) {
          const std::string path = spell(root, at);
          throw InputError(at_location(file, line_of(kv.first), (path.empty() ? std::string("(top level)") : path) +
                                                                    ": a key must be a name, got " + type_name(kv.first)));
        }
        const std::string& key = kv.first.Scalar();
        const PathPart sub{at, &key, 0};
        if (!seen.insert(key).second)
          throw InputError(at_location(file, line_of(kv.first), spell(root, &sub) + ": key '" + key + "' appears twice in this map"));
        check(kv.second, &sub, depth + 1);
      }
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        const PathPart sub{at, nullptr, i};
        check(node[i], &sub, depth + 1);
      }
    }
  }
};

void check_map_keys(const YAML::Node& node, const std::string& path, const std::string& file, bool lines = true) {
  KeyCheck{path, file, lines}.check(node, nullptr, 0);
}

// A path part of digits indexes a list: too many digits is past the end of any list.
std::size_t list_index(const std::string& part) {
  return part.size() > 9 ? std::numeric_limits<std::size_t>::max() : std::stoul(part);
}

}  // namespace

bool Range::contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + number_text(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + number_text(hi);
  return "finite";
}

ConfigNode::ConfigNode(YAML::Node node, std::string path, std::shared_ptr<ConfigContext> ctx)
    : node_(node), path_(std::move(path)), ctx_(std::move(ctx)) {}

const std::string& ConfigNode::file() const { return ctx_->file; }
std::filesystem::path ConfigNode::base_dir() const { return ctx_->base_dir; }

namespace {
// Whether `path` is a value set with --set or lies inside one: its YAML mark points into the
// --set text, not into the file.
bool from_command_line(const ConfigContext& ctx, const std::string& path) {
  for (const auto& o : ctx.overridden)
    if (path.compare(0, o.size(), o) == 0 && (path.size() == o.size() || path[o.size()] == '.' || path[o.size()] == '['))
      return true;
  return false;
}
}  // namespace

int ConfigNode::line() const {
  const YAML::Mark m = node_.Mark();
  return m.is_null() || from_command_line(*ctx_, path_) ? 0 : m.line + 1;
}

std::string ConfigNode::where() const {
  std::string key = path_.empty() ? std::string("(top level)") : path_;
  if (from_command_line(*ctx_, path_)) key += " (set on the command line)";
  return at_location(ctx_->file, line(), key);
}

void ConfigNode::fail(const std::string& what) const { throw InputError(where() + ": " + what); }

std::string ConfigNode::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ConfigNode::record(const std::string& key) const { ctx_->asked[path_].insert(key); }

bool ConfigNode::has(const std::string& key) const {
  record(key);
  if (!node_.IsMap()) return false;
  const YAML::Node c = node_[key];
  return c.IsDefined() && !c.IsNull();
}

ConfigNode ConfigNode::child(const std::string& key) const {
  record(key);
  if (!node_.IsMap()) fail("expected a map with key '" + key + "', got " + type_name(node_));
  const YAML::Node c = node_[key];
  if (!c.IsDefined() || c.IsNull()) {
    // Suggest from the keys present that nobody asked for here (those are valid, not misspelt).
    const auto& asked = ctx_->asked[path_];
    std::vector<std::string> present;
    for (const auto& kv : node_)
      if (!asked.count(kv.first.Scalar())) present.push_back(kv.first.Scalar());
    fail("missing required key '" + key + "'" + did_you_mean(key, present));
  }
  return ConfigNode(c, child_path(key), ctx_);
}

std::optional<ConfigNode> ConfigNode::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return ConfigNode(node_[key], child_path(key), ctx_);
}

double ConfigNode::as_number(Range r) const {
  if (!node_.IsScalar()) fail("expected a number, got " + type_name(node_));
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number, got " + type_name(node_));
  }
  if (!std::isfinite(v)) fail("expected a finite number, got " + type_name(node_));
  if (!r.contains(v)) fail("value " + number_text(v) + " is out of range: expected " + r.describe());
  return v;
}

int ConfigNode::as_int(Range r) const {
  const double v = as_number(r);
  if (v != std::floor(v) || std::fabs(v) > 2e9) fail("expected an integer, got " + type_name(node_));
  return static_cast<int>(v);
}

bool ConfigNode::as_bool() const {
  if (node_.IsScalar()) {
    const std::string s = node_.Scalar();
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
  }
  fail("expected true or false, got " + type_name(node_));
}

std::string ConfigNode::as_string() const {
  if (!node_.IsScalar() || node_.Scalar().empty()) fail("expected a text value, got " + type_name(node_));
  return node_.Scalar();
}

std::string ConfigNode::as_choice(const std::vector<std::string>& allowed) const {
  const std::string s = as_string();
  for (const auto& a : allowed)
    if (a == s) return s;
  fail("unknown value '" + s + "'" + did_you_mean(s, allowed) + "; expected one of: " + join(allowed));
}

std::vector<double> ConfigNode::as_numbers(std::size_t expected_size) const {
  if (!node_.IsSequence()) fail("expected a list of numbers, got " + type_name(node_));
  if (expected_size && node_.size() != expected_size)
    fail("expected a list of " + std::to_string(expected_size) + " numbers, got " +
         std::to_string(node_.size()));
  std::vector<double> out;
  for (const auto& it : items()) out.push_back(it.as_number());
  return out;
}

std::vector<std::string> ConfigNode::as_strings() const {
  if (node_.IsScalar()) return {as_string()};
  if (!node_.IsSequence()) fail("expected a name or a list of names, got " + type_name(node_));
  std::vector<std::string> out;
  for (const auto& it : items()) out.push_back(it.as_string());
  return out;
}

std::vector<ConfigNode> ConfigNode::items() const {
  if (!node_.IsSequence()) fail("expected a list, got " + type_name(node_));
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", ctx_);
  return out;
}

std::vector<std::string> ConfigNode::keys() const {
  if (!node_.IsMap()) fail("expected a map, got " + type_name(node_));
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    out.push_back(kv.first.as<std::string>());
    record(out.back());
  }
  return out;
}

double ConfigNode::number(const std::string& key, Range r) const { return child(key).as_number(r); }

double ConfigNode::number(const std::string& key, double fallback, Range r) const {
  auto c = optional_child(key);
  return c ? c->as_number(r) : fallback;
}

int ConfigNode::integer(const std::string& key, int fallback, Range r) const {
  auto c = optional_child(key);
  return c ? c->as_int(r) : fallback;
}

bool ConfigNode::flag(const std::string& key, bool fallback) const {
  auto c = optional_child(key);
  return c ? c->as_bool() : fallback;
}

std::string ConfigNode::string(const std::string& key) const { return child(key).as_string(); }

std::string ConfigNode::string(const std::string& key, const std::string& fallback) const {
  auto c = optional_child(key);
  return c ? c->as_string() : fallback;
}

std::string ConfigNode::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& allowed) const {
  auto c = optional_child(key);
  return c ? c->as_choice(allowed) : fallback;
}

std::filesystem::path ConfigNode::existing_file(const std::string& key) const {
  const ConfigNode c = child(key);
  std::filesystem::path p = c.as_string();
  if (p.is_relative()) p = base_dir() / p;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) c.fail("file not found: " + p.string());
  return p;
}

Config Config::load(const std::filesystem::path& file) {
  Config cfg;
  cfg.ctx_ = std::make_shared<ConfigContext>();
  cfg.ctx_->file = file.string();
  cfg.ctx_->base_dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(file.string() + ": is a directory, expected a config file (a scene in YAML)");
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the config file");
  try {
    cfg.doc_ = YAML::Load(in);
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp's own message is "bad file"
    throw InputError(at_location(file.string(), e.mark.line + 1,
                                 "not valid YAML: nested too deeply (" + std::to_string(e.depth()) + " levels)"));
  } catch (const YAML::ParserException& e) {
    throw InputError(at_location(file.string(), e.mark.line + 1, "not valid YAML: " + e.msg));
  }
  if (!cfg.doc_.IsMap())
    throw InputError(file.string() + ": " +
                     (cfg.doc_.IsNull() ? std::string("the file is empty") : "got " + type_name(cfg.doc_)) +
                     "; expected a YAML map of scene sections (mesh, materials, ...)");
  check_map_keys(cfg.doc_, "", file.string());
  return cfg;
}

Config Config::from_map(const YAML::Node& map, const std::string& origin, const std::filesystem::path& base_dir) {
  Config cfg;
  cfg.ctx_ = std::make_shared<ConfigContext>();
  cfg.ctx_->file = origin;
  cfg.ctx_->base_dir = base_dir;
  cfg.doc_ = map;
  return cfg;
}

void Config::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected KEY.PATH=VALUE");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + assignment + ": the value is not valid YAML: " + e.what());
  }
  check_map_keys(value, assignment.substr(0, eq), "--set " + assignment, false);
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  // Walk down, creating maps as needed. A numeric part indexes a list.
  std::vector<YAML::Node> chain{doc_};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node cur = chain.back();
    const std::string& k = parts[i];
    const bool index = !k.empty() && k.find_first_not_of("0123456789") == std::string::npos;
    if (index) {
      if (!cur.IsSequence() || list_index(k) >= cur.size())
        throw InputError("--set " + assignment + ": '" + k + "' is not an index of a list here");
      chain.push_back(cur[list_index(k)]);
    } else {
      if (cur.IsDefined() && !cur.IsNull() && !cur.IsMap())
        throw InputError("--set " + assignment + ": '" + k + "' is not below a map");
      chain.push_back(cur[k]);
    }
  }
  YAML::Node parent = chain.back();
  const std::string& last = parts.back();
  if (parent.IsSequence()) {
    if (last.empty() || last.find_first_not_of("0123456789") != std::string::npos)
      throw InputError("--set " + assignment + ": '" + last + "' is not an index of a list here");
    if (list_index(last) >= parent.size())
      throw InputError("--set " + assignment + ": index " + last + " is past the end of the list");
    parent[list_index(last)] = value;
  } else {
    if (parent.IsDefined() && !parent.IsNull() && !parent.IsMap())
      throw InputError("--set " + assignment + ": '" + last + "' is not below a map");
    parent[last] = value;
  }
  // Record the dotted path the way ConfigNode spells it (list indices in brackets).
  std::string spelled;
  for (const auto& p : parts) {
    const bool index = !p.empty() && p.find_first_not_of("0123456789") == std::string::npos;
    spelled += index ? "[" + p + "]" : (spelled.empty() ? p : "." + p);
  }
  ctx_->overridden.insert(spelled);
}

ConfigNode Config::root() const { return ConfigNode(doc_, "", ctx_); }
const std::string& Config::file() const { return ctx_->file; }

namespace {

void check_keys(const YAML::Node& node, const std::string& path, const ConfigContext& ctx) {
  if (node.IsMap()) {
    const auto it = ctx.asked.find(path);
    if (it == ctx.asked.end()) return;  // a map nobody opened: its parent reported it already
    const std::vector<std::string> valid(it->second.begin(), it->second.end());
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      const std::string sub = path.empty() ? key : path + "." + key;
      if (!it->second.count(key)) {
        const YAML::Mark m = kv.first.Mark();
        const bool set = from_command_line(ctx, sub);
        throw InputError(at_location(ctx.file, m.is_null() || set ? 0 : m.line + 1,
                                     sub + (set ? " (set on the command line)" : "") + ": unknown key" +
                                         did_you_mean(key, valid) +
                                         "; valid keys here: " + join(valid)));
      }
      check_keys(kv.second, sub, ctx);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      check_keys(node[i], path + "[" + std::to_string(i) + "]", ctx);
  }
}

}  // namespace

void Config::reject_unknown_keys() const { check_keys(doc_, "", *ctx_); }

}  // namespace poroheart

#pragma once
// Registry<Base>: model name -> factory (PETSc XXXRegister, svMultiPhysics Factory<Base>).
// Registration is explicit (models/*/register.cpp, called from register_builtin), never static.
#include <concepts>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/parameters.hpp"
#include "core/suggest.hpp"

namespace poroheart {

template <class Base>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string doc;
    std::vector<ParamSpec> params;
    std::vector<KeySpec> keys;  // the model's own keys, which it reads from its block
    std::function<std::unique_ptr<Base>(const Params&, const ConfigNode*)> build;
    // block: the model's config block; null when it is built from parameters alone.
    std::unique_ptr<Base> make(const Params& p, const ConfigNode* block = nullptr) const { return build(p, block); }
  };

  explicit Registry(std::string family) : family_(std::move(family)) {}

  // A model is built as Model(params), or, if it reads keys of its own, as Model(params, block).
  template <std::derived_from<Base> Model>
  void add(std::string name, std::string doc, std::vector<ParamSpec> params, std::vector<KeySpec> keys = {}) {
    if (entries_.count(name)) throw std::logic_error(family_ + " model '" + name + "' registered twice");
    Entry e{name, std::move(doc), std::move(params), std::move(keys),
            [](const Params& p, const ConfigNode* block) -> std::unique_ptr<Base> {
              if constexpr (std::constructible_from<Model, const Params&, const ConfigNode*>)
                return std::make_unique<Model>(p, block);
              else
                return std::make_unique<Model>(p);
            }};
    entries_.emplace(std::move(name), std::move(e));
  }

  bool contains(const std::string& name) const { return entries_.count(name) > 0; }

  // Unknown names list the known ones and the closest match.
  const Entry& find(const std::string& name) const {
    const auto it = entries_.find(name);
    if (it == entries_.end())
      throw InputError("unknown " + family_ + " model '" + name + "'" + did_you_mean(name, names()) +
                       "; known " + family_ + " models: " + join(names()));
    return it->second;
  }

  // Builds the model named by block.type with its parameters (and own keys) read from the block.
  std::unique_ptr<Base> create(const ConfigNode& block) const {
    const ConfigNode type = block.child("type");
    const std::string name = type.as_string();
    const Entry* e = nullptr;
    try {
      e = &find(name);
    } catch (const InputError& err) {
      type.fail(err.what());
    }
    return e->make(read_params(block, e->params), &block);
  }

  std::unique_ptr<Base> create_default(const std::string& name) const {
    const Entry& e = find(name);
    return e.make(default_params(e.params));
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& kv : entries_) out.push_back(kv.first);
    return out;
  }
  const std::map<std::string, Entry>& entries() const { return entries_; }
  const std::string& family() const { return family_; }

 private:
  std::string family_;
  std::map<std::string, Entry> entries_;
};

}  // namespace poroheart

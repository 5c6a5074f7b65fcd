#include "quadtune/optimizers/registry.h"
#include "quadtune/util/join.h"

namespace quadtune {

void OptimizerRegistry::add(OptimizerInfo info, Factory factory) {
  if (contains(info.name))
    throw std::invalid_argument("optimizer '" + info.name + "' is already registered");
  entries_.push_back({info.name, std::move(factory)});
  infos_.push_back(std::move(info));
}

void OptimizerRegistry::add_family(std::string prefix, OptimizerInfo info, FamilyFactory factory) {
  families_.push_back({std::move(prefix), std::move(factory), {}});
  infos_.push_back(std::move(info));
}

void OptimizerRegistry::add_wrapper_family(std::string prefix, OptimizerInfo info,
                                           WrapperFactory factory) {
  families_.push_back({std::move(prefix), {}, std::move(factory)});
  infos_.push_back(std::move(info));
}

std::string objective_kind(const OptimizerInfo& info) {
  if (info.single_objective && info.multi_objective) return "single- and multi-objective";
  return info.multi_objective ? "multi-objective" : "single-objective";
}

bool OptimizerRegistry::contains(std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.name == name) return true;
  for (const Family& f : families_) {
    if (name.substr(0, f.prefix.size()) != f.prefix) continue;
    try {
      f.make(*this, name.substr(f.prefix.size()), {});
      return true;
    } catch (const std::invalid_argument&) {
    }
  }
  return false;
}

Optimizer OptimizerRegistry::make(std::string_view name,
                                  std::span<const OptionAssignment> options) const {
  for (const Entry& e : entries_)
    if (e.name == name) return e.factory(options);
  for (const Family& f : families_)
    if (name.substr(0, f.prefix.size()) == f.prefix)
      return f.make(*this, name.substr(f.prefix.size()), options);
  const std::string valid = join_names(infos_, [](const OptimizerInfo& i) { return i.name; });
  throw std::invalid_argument("unknown optimizer '" + std::string(name) + "' (valid: " + valid +
                              ")");
}

QualifiedOption parse_qualified_option(std::string_view text) {
  const std::size_t eq = text.find('=');
  const std::size_t dot = text.substr(0, eq).rfind('.');
  if (eq == std::string_view::npos || dot == std::string_view::npos || dot == 0 || dot + 1 == eq)
    throw std::invalid_argument("expected an option as name.key=value, got '" + std::string(text) +
                                "'");
  return {std::string(text.substr(0, dot)), std::string(text.substr(dot + 1, eq - dot - 1)),
          std::string(text.substr(eq + 1))};
}

}  // namespace quadtune

#include "quadtune/reports/reference_optima.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace quadtune::reports {
namespace {

const nlohmann::json& member(const nlohmann::json& object, const char* key,
                             const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end())
    throw std::invalid_argument(std::string(kReferenceOptimaFile) + ": " + where + " has no \"" +
                                key + "\"");
  return *it;
}

double finite_number(const nlohmann::json& object, const char* key, const std::string& where) {
  const nlohmann::json& v = member(object, key, where);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw std::invalid_argument(std::string(kReferenceOptimaFile) + ": " + where + "'s \"" + key +
                                "\" is not a finite number");
  return v.get<double>();
}

// "how it was found": a string as it stands, or the campaign that found it.
std::string found_by(const nlohmann::json& entry, const std::string& where) {
  const nlohmann::json& f = member(entry, "found_by", where);
  if (f.is_string()) return f.get<std::string>();
  if (!f.is_object() || !f.contains("command") || !f["command"].is_string())
    throw std::invalid_argument(std::string(kReferenceOptimaFile) + ": " + where +
                                "'s \"found_by\" has no \"command\"");
  std::string s = f["command"].get<std::string>();
  s.insert(0, 1, '`');
  s += '`';
  if (f.contains("optimizer") && f.contains("seed"))
    s += ", " + f["optimizer"].get<std::string>() + " with seed " + f["seed"].dump();
  return s;
}

ReferenceOptimum base(const nlohmann::json& entry, const std::string& name) {
  ReferenceOptimum r;
  r.problem = name;
  r.family = name;
  const nlohmann::json& id = member(entry, "function_id", name);
  if (!id.is_number_integer())
    throw std::invalid_argument(std::string(kReferenceOptimaFile) + ": " + name +
                                "'s \"function_id\" is not an integer");
  r.function_id = id.get<int>();
  r.f_ref = finite_number(entry, "f_ref", name);
  r.found_by = found_by(entry, name);
  return r;
}

int integer_in(const nlohmann::json& object, const char* key, int low, int high,
               const std::string& where) {
  const nlohmann::json& v = member(object, key, where);
  if (!v.is_number_integer() || v.get<long long>() < low || v.get<long long>() > high)
    throw std::invalid_argument(std::string(kReferenceOptimaFile) + ": " + where + "'s \"" + key +
                                "\" is not an integer in " + std::to_string(low) + ".." +
                                std::to_string(high));
  return static_cast<int>(v.get<long long>());
}

CocoIds parse_coco(const nlohmann::json& j) {
  CocoIds c;
  if (!j.contains("coco")) return c;
  const nlohmann::json& o = j["coco"];
  if (!o.is_object())
    throw std::invalid_argument(std::string(kReferenceOptimaFile) + ": \"coco\" is not an object");
  // cocopp's noiseless range, 1-92, in three ranges that follow each other.
  c.catalogued_last = integer_in(o, "catalogued_last", 1, 92, "coco");
  c.test_functions_first = integer_in(o, "test_functions_first", c.catalogued_last + 1, 92, "coco");
  c.test_functions_last = integer_in(o, "test_functions_last", c.test_functions_first, 92, "coco");
  c.uncatalogued_first = integer_in(o, "uncatalogued_first", c.test_functions_last + 1, 92, "coco");
  c.uncatalogued_last = integer_in(o, "uncatalogued_last", c.uncatalogued_first, 92, "coco");
  return c;
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

// "sphere:5" -> ("sphere", 5); nullopt unless the part after ':' is a positive integer.
std::optional<std::pair<std::string, std::size_t>> split_family(std::string_view problem) {
  const std::size_t colon = problem.rfind(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const std::string_view digits = problem.substr(colon + 1);
  std::size_t n = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (error != std::errc() || end != digits.data() + digits.size() || n == 0) return std::nullopt;
  return std::make_pair(std::string(problem.substr(0, colon)), n);
}

}  // namespace

ReferenceOptima ReferenceOptima::parse(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(std::string(kReferenceOptimaFile) + " is not valid JSON");
  }
  if (!j.is_object() || !j.contains("problems") || !j["problems"].is_object() ||
      !j.contains("test_functions") || !j["test_functions"].is_object())
    throw std::invalid_argument(std::string(kReferenceOptimaFile) +
                                " needs the objects \"problems\" and \"test_functions\"");
  ReferenceOptima out;
  out.problems_ = j["problems"];
  out.families_ = j["test_functions"];
  out.coco_ = parse_coco(j);
  // Everything is checked once here, so that find() cannot fail later.
  for (const auto& [name, entry] : out.problems_.items()) {
    const ReferenceOptimum r = base(entry, name);
    if (r.function_id < 1 || r.function_id > out.coco_.catalogued_last)
      throw std::invalid_argument(
          std::string(kReferenceOptimaFile) + ": " + name + "'s \"function_id\" is not in 1.." +
          std::to_string(out.coco_.catalogued_last) + ", the COCO ids of catalogued problems");
    const nlohmann::json& x = member(entry, "x", name);
    if (!x.is_array() || x.empty())
      throw std::invalid_argument(std::string(kReferenceOptimaFile) + ": " + name +
                                  "'s \"x\" is not a list of numbers");
    for (const nlohmann::json& v : x)
      if (!v.is_number())
        throw std::invalid_argument(std::string(kReferenceOptimaFile) + ": " + name +
                                    "'s \"x\" is not a list of numbers");
  }
  for (const auto& [name, entry] : out.families_.items()) {
    base(entry, name);
    finite_number(entry, "x_each", name);
    if (entry.contains("coco_function_id"))
      integer_in(entry, "coco_function_id", out.coco_.test_functions_first,
                 out.coco_.test_functions_last, name);
  }
  return out;
}

const ReferenceOptima& ReferenceOptima::builtin() {
  static const ReferenceOptima optima = parse(reference_optima_json());
  return optima;
}

std::optional<ReferenceOptimum> ReferenceOptima::find(std::string_view problem) const {
  const std::string name(problem);
  if (const auto it = problems_.find(name); it != problems_.end()) {
    ReferenceOptimum r = base(*it, name);
    r.x = (*it)["x"].get<std::vector<double>>();
    r.coco_id = r.function_id;
    return r;
  }
  const auto family = split_family(problem);
  if (!family) return std::nullopt;
  const auto it = families_.find(family->first);
  if (it == families_.end()) return std::nullopt;
  ReferenceOptimum r = base(*it, family->first);
  r.problem = name;
  r.analytic = true;
  r.x.assign(family->second, (*it)["x_each"].get<double>());
  r.coco_id = it->value("coco_function_id", 0);
  return r;
}

std::map<std::string, int> coco_ids(const std::vector<std::string>& problems,
                                    const ReferenceOptima& optima) {
  std::map<std::string, int> out;
  std::vector<std::string> uncatalogued;
  for (const std::string& p : problems) {
    const std::optional<ReferenceOptimum> r = optima.find(p);
    if (r && r->coco_id > 0)
      out[p] = r->coco_id;
    else
      uncatalogued.push_back(p);
  }
  std::sort(uncatalogued.begin(), uncatalogued.end());
  uncatalogued.erase(std::unique(uncatalogued.begin(), uncatalogued.end()), uncatalogued.end());
  const CocoIds& c = optima.coco();
  const auto size = static_cast<std::uint64_t>(c.uncatalogued_last - c.uncatalogued_first + 1);
  if (uncatalogued.size() > size)
    throw std::invalid_argument(std::to_string(uncatalogued.size()) +
                                " problems without a COCO id in " + kReferenceOptimaFile +
                                ", more than the " + std::to_string(size) + " ids " +
                                std::to_string(c.uncatalogued_first) + ".." +
                                std::to_string(c.uncatalogued_last) + " for them");
  std::vector<bool> used(size, false);
  for (const std::string& p : uncatalogued) {
    std::uint64_t slot = fnv1a(p) % size;
    while (used[slot]) slot = (slot + 1) % size;
    used[slot] = true;
    out[p] = c.uncatalogued_first + static_cast<int>(slot);
  }
  return out;
}

}  // namespace quadtune::reports

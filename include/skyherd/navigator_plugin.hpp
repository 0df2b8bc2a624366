// A C++ class as a skyherd navigator plugin (docs/plugins.md): the C entry
// point of navigator_plugin.h made from a class
//
//   class MyNavigator {
//    public:
//     MyNavigator(const skyherd_scenario_info& info, const skyherd::plugin::Params& params);
//     std::array<double, 3> act(const skyherd_observation& obs);  // m/s^2
//     const char* status() const;                                  // optional: the mode
//   };
//   SKYHERD_NAVIGATOR_PLUGIN(MyNavigator, "my_navigator")
//
// An exception thrown by the constructor or act() becomes the plugin's error
// message: skyherd stops the run with it (exit status 6), naming the step.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "skyherd/navigator_plugin.h"

namespace skyherd::plugin {

// navigator.plugin.params by name.
class Params {
 public:
  Params(const skyherd_param* params, int32_t n) {
    for (int32_t k = 0; k < n; ++k) by_name_[params[k].name] = &params[k];
  }
  bool has(const std::string& name) const { return by_name_.count(name) != 0; }
  // A number (an integer is taken as a number too), or `fallback` when absent.
  double number(const std::string& name, double fallback) const {
    const skyherd_param* p = find(name);
    if (!p) return fallback;
    if (p->type == SKYHERD_PARAM_NUMBER) return p->number;
    if (p->type == SKYHERD_PARAM_INT) return static_cast<double>(p->int_value);
    throw std::invalid_argument("parameter " + name + " is not a number");
  }
  std::int64_t integer(const std::string& name, std::int64_t fallback) const {
    const skyherd_param* p = find(name);
    if (!p) return fallback;
    if (p->type != SKYHERD_PARAM_INT) throw std::invalid_argument("parameter " + name + " is not an integer");
    return p->int_value;
  }
  bool flag(const std::string& name, bool fallback) const {
    const skyherd_param* p = find(name);
    if (!p) return fallback;
    if (p->type != SKYHERD_PARAM_BOOL) throw std::invalid_argument("parameter " + name + " is not true/false");
    return p->bool_value != 0;
  }
  std::string text(const std::string& name, const std::string& fallback) const {
    const skyherd_param* p = find(name);
    if (!p) return fallback;
    if (p->type != SKYHERD_PARAM_STRING) throw std::invalid_argument("parameter " + name + " is not a string");
    return p->string;
  }
  std::vector<double> numbers(const std::string& name) const {
    const skyherd_param* p = find(name);
    if (!p) return {};
    if (p->type != SKYHERD_PARAM_NUMBER_LIST)
      throw std::invalid_argument("parameter " + name + " is not a list of numbers");
    return std::vector<double>(p->list, p->list + p->list_size);
  }

 private:
  const skyherd_param* find(const std::string& name) const {
    const auto it = by_name_.find(name);
    return it == by_name_.end() ? nullptr : it->second;
  }
  std::map<std::string, const skyherd_param*> by_name_;
};

namespace detail {

inline void write_error(char* error, size_t size, const char* what) {
  if (error && size > 0) std::snprintf(error, size, "%s", what);
}

template <class T, class = void>
struct has_status : std::false_type {};
template <class T>
struct has_status<T, std::void_t<decltype(std::declval<const T&>().status())>> : std::true_type {};

template <class T>
const skyherd_navigator_plugin* table(const char* name) {
  static const skyherd_navigator_plugin t = [name] {
    skyherd_navigator_plugin p{};
    p.api_version = SKYHERD_NAVIGATOR_API_VERSION;
    p.name = name;
    p.create = [](const skyherd_scenario_info* info, const skyherd_param* params, int32_t n,
                  char* error, size_t size) -> void* {
      try {
        return new T(*info, Params(params, n));
      } catch (const std::exception& e) {
        write_error(error, size, e.what());
      } catch (...) {
        write_error(error, size, "unknown exception in the constructor");
      }
      return nullptr;
    };
    p.act = [](void* self, const skyherd_observation* obs, double a[3], char* error, size_t size) -> int {
      try {
        const std::array<double, 3> out = static_cast<T*>(self)->act(*obs);
        a[0] = out[0], a[1] = out[1], a[2] = out[2];
        return 0;
      } catch (const std::exception& e) {
        write_error(error, size, e.what());
      } catch (...) {
        write_error(error, size, "unknown exception in act()");
      }
      return 1;
    };
    if constexpr (has_status<T>::value)
      p.status = [](void* self) -> const char* { return static_cast<const T*>(self)->status(); };
    p.destroy = [](void* self) { delete static_cast<T*>(self); };
    return p;
  }();
  return &t;
}

}  // namespace detail
}  // namespace skyherd::plugin

// Exports the entry point for the class T, named `name` in messages.
#define SKYHERD_NAVIGATOR_PLUGIN(T, name)                                                       \
  extern "C" SKYHERD_PLUGIN_EXPORT const skyherd_navigator_plugin* skyherd_navigator_plugin_entry( \
      void) {                                                                                   \
    return skyherd::plugin::detail::table<T>(name);                                            \
  }

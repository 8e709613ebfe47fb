// Registration of the plugins a shared library provides.
//
// What it is for: a plugin library ends with exactly one line,
//
//   HANAV_PLUGIN_LIBRARY(register_my_plugins)
//
// where `void register_my_plugins(hanav::Registrar& r)` calls `r.add(hanav::describe<MyTerm>(...))`
// once per plugin. The macro exports two Boost.DLL aliases in the private section `hanav`: the ABI
// descriptor (`hanav_abi`) and the registration entry (`hanav_register`). Nothing else is exported
// (build with -fvisibility=hidden; the CMake helper `hanav_add_plugin` does). Use it once per
// library, at global scope.
//
// Lifecycle: the host reads `hanav_abi`, checks it, then calls `hanav_register` once with a
// `Registrar`; it later calls `create` for each plugin instance of a pipeline. Objects are destroyed
// through their virtual destructor before the library is unloaded.
#pragma once

#ifndef BOOST_DLL_USE_STD_FS
#define BOOST_DLL_USE_STD_FS  // ARCHITECTURE.md §4: otherwise boost::system symbols block dlclose
#endif

#include <boost/dll/alias.hpp>
#include <string>
#include <type_traits>
#include <utility>

#include "hanav/abi.hpp"
#include "hanav/params.hpp"
#include "hanav/plugin.hpp"

namespace hanav {

struct PluginDescriptor {
  PluginKind kind = PluginKind::kLayer;
  std::string name;         // snake_case, unique within its kind
  std::string version;      // the plugin's own version, e.g. "1.0.0"
  std::string summary;      // one line for `hanav plugins`
  ParamSchema schema;
  Plugin* (*create)() = nullptr;  // returns a new object owned by the caller
};

class Registrar {
 public:
  Registrar() = default;
  Registrar(const Registrar&) = delete;
  Registrar& operator=(const Registrar&) = delete;
  virtual ~Registrar() = default;
  virtual void add(PluginDescriptor descriptor) = 0;
};

// Describes plugin class `T` (which derives from one kind interface and is default-constructible).
template <class T>
PluginDescriptor describe(std::string name, std::string version, std::string summary, ParamSchema schema) {
  static_assert(std::is_base_of_v<Plugin, T>, "a hanav plugin derives from one of the kind interfaces");
  static_assert(std::is_default_constructible_v<T>, "a hanav plugin is default-constructible; configure it");
  PluginDescriptor d;
  d.kind = T::kKind;
  d.name = std::move(name);
  d.version = std::move(version);
  d.summary = std::move(summary);
  d.schema = std::move(schema);
  d.create = []() -> Plugin* { return new T(); };
  return d;
}

using AbiEntry = const AbiDescriptor*();
using RegisterEntry = void(Registrar&);

}  // namespace hanav

#define HANAV_PLUGIN_LIBRARY(register_function)                                    \
  static const ::hanav::AbiDescriptor* hanav_library_abi() {                       \
    static constexpr ::hanav::AbiDescriptor kDescriptor = ::hanav::current_abi();  \
    return &kDescriptor;                                                           \
  }                                                                                \
  static void hanav_library_register(::hanav::Registrar& registrar) {              \
    register_function(registrar);                                                  \
  }                                                                                \
  BOOST_DLL_ALIAS_SECTIONED(hanav_library_abi, hanav_abi, hanav)                   \
  BOOST_DLL_ALIAS_SECTIONED(hanav_library_register, hanav_register, hanav)

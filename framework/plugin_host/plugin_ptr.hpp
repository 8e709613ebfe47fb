// Owning pointer to a plugin object that keeps the plugin's library mapped while it lives.
//
// Boost.DLL's rule (ecosystem.md §2.2): a library must stay loaded while anything created by its
// code is alive. The deleter holds a reference to the library, so the object is destroyed (through
// its virtual destructor, code inside the library) strictly before the library can be unloaded.
#pragma once

#include <memory>
#include <utility>

#include "hanav/plugin.hpp"

namespace boost::dll {
class shared_library;
}

namespace hanav::framework {

class LibraryHoldingDeleter {
 public:
  LibraryHoldingDeleter() = default;
  explicit LibraryHoldingDeleter(std::shared_ptr<const boost::dll::shared_library> library)
      : library_(std::move(library)) {}
  void operator()(Plugin* plugin) const {
    delete plugin;  // virtual destructor: runs inside the plugin library, still mapped here
  }

 private:
  std::shared_ptr<const boost::dll::shared_library> library_;  // null for statically linked plugins
};

template <class T>
using PluginPtr = std::unique_ptr<T, LibraryHoldingDeleter>;

}  // namespace hanav::framework

#include "client/export/matio_library.h"

#include <dlfcn.h>

#include <string>

#include "core/invalid_argument.h"

namespace foid::client {
namespace {

// The name of the library that the headers we compiled against belong to (client/CMakeLists.txt
// reads it off the library pkg-config found).
constexpr const char* kMatioSoname = FOID_MATIO_SONAME;

[[noreturn]] void Unavailable(const std::string& why) {
  throw InvalidArgument("--format", std::string("mat needs libmatio (") + kMatioSoname +
                                        "), which " + why +
                                        " (Debian: apt-get install libmatio11)");
}

template <typename Function>
void Resolve(void* library, const char* name, Function& function) {
  function = reinterpret_cast<Function>(dlsym(library, name));
  if (function == nullptr) Unavailable(std::string("has no ") + name);
}

MatioLibrary Load() {
  // Never closed: the functions are used until the process ends.
  void* library = dlopen(kMatioSoname, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* error = dlerror();
    Unavailable(std::string("could not be loaded: ") + (error ? error : "unknown error"));
  }
  MatioLibrary matio{};
  Resolve(library, "Mat_CreateVer", matio.create_ver);
  Resolve(library, "Mat_Close", matio.close);
  Resolve(library, "Mat_VarCreate", matio.var_create);
  Resolve(library, "Mat_VarCreateStruct2", matio.var_create_struct);
  Resolve(library, "Mat_VarSetStructFieldByName", matio.var_set_struct_field_by_name);
  Resolve(library, "Mat_VarWrite", matio.var_write);
  Resolve(library, "Mat_VarFree", matio.var_free);
  return matio;
}

}  // namespace

const MatioLibrary& Matio() {
  static const MatioLibrary matio = Load();  // a throw leaves it to be tried again
  return matio;
}

}  // namespace foid::client

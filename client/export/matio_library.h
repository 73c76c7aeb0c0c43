#pragma once

#include <matio.h>

namespace foid::client {

// libmatio, opened when the first MAT file is written instead of when foid starts. It brings
// some 35 libraries (HDF5, curl, GnuTLS, Kerberos, LDAP …) whose loading and relocation took
// 11 ms of every foid command's start: a program linked to matio alone started in 14.1 ms, one
// linked to nothing in 2.8 ms. Only `foid export --format mat` needs it.
struct MatioLibrary {
  decltype(&Mat_CreateVer) create_ver;
  decltype(&Mat_Close) close;
  decltype(&Mat_VarCreate) var_create;
  decltype(&Mat_VarCreateStruct2) var_create_struct;
  decltype(&Mat_VarSetStructFieldByName) var_set_struct_field_by_name;
  decltype(&Mat_VarWrite) var_write;
  decltype(&Mat_VarFree) var_free;
};

/// The library, loaded at the first call (thread-safe) and kept loaded until the process ends.
/// Throws InvalidArgument naming --format when it cannot be loaded or lacks a function.
const MatioLibrary& Matio();

}  // namespace foid::client

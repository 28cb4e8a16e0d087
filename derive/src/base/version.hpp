// The version of derive, as CMake's project() states it (printed by --version and in every
// generated file's first line).
#pragma once

#ifndef DERIVE_VERSION
#define DERIVE_VERSION "0.0.0"  // a build outside CMake
#endif

#pragma once
/// conga::urdf: serial chains read from URDF files (compiled component, link `conga::urdf`).
/// See docs/urdf.md.
#include <conga/urdf/chain_description.hpp>
#include <conga/urdf/load_chain.hpp>
#include <conga/urdf/load_chain_description.hpp>
#include <conga/urdf/load_error.hpp>

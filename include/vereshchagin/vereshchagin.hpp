#pragma once
// Umbrella header: every header-only part of vereshchagin (the URDF loader is separate:
// vereshchagin/io/urdf.hpp, target vereshchagin::urdf).

#include "vereshchagin/version.hpp"
#include "vereshchagin/spatial/spatial.hpp"

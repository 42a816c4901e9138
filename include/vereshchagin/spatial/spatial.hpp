#pragma once
// Everything of the spatial-algebra core.

#include "vereshchagin/spatial/articulated_body_inertia.hpp"
#include "vereshchagin/spatial/force.hpp"
#include "vereshchagin/spatial/motion.hpp"
#include "vereshchagin/spatial/products.hpp"
#include "vereshchagin/spatial/rigid_body_inertia.hpp"
#include "vereshchagin/spatial/rotation.hpp"
#include "vereshchagin/spatial/spatial_vector.hpp"
#include "vereshchagin/spatial/transform.hpp"
#include "vereshchagin/spatial/types.hpp"

// The collision sections of a job (io/FORMAT.md): [solids], [obstacles], [collision] and
// [path NAME]. job_config.cpp hands them here; the result is the CollisionSpec the
// searches read (null when the job has none of these sections).
#pragma once

#include <memory>
#include <string>

#include "collision/spec.hpp"
#include "io/ini_reader.hpp"
#include "model/parameters.hpp"

namespace thom {

/// One of [solids], [obstacles], [collision], [path NAME].
bool is_collision_section(const std::string& name);

/// Reads the collision sections of `doc` (throws ConfigError naming the line and key).
std::shared_ptr<const CollisionSpec> read_collision(const std::string& path, const IniDocument& doc,
                                                    const Parameters& manipulator);

}  // namespace thom

#include "viewer/passes/wedge_term_programs.h"

#include "shader_interface.h"
#include "viewer/passes/planar_clip.h"

namespace wedge::viewer {

WedgeTermPrograms::WedgeTermPrograms(
    std::string name, std::vector<std::reference_wrapper<const shaders::StageSource>> stages)
    : name_(std::move(name)), stages_(std::move(stages)) {}

const Program& WedgeTermPrograms::variant(int light_shape, int coverage_mode) {
  std::unique_ptr<Program>& program = programs_[{light_shape, coverage_mode}];
  if (!program)
    program = std::make_unique<Program>(name_, stages_,
                                        "#define WEDGE_LIGHT_SHAPE " + std::to_string(light_shape) +
                                            "\n#define WEDGE_COVERAGE_MODE " +
                                            std::to_string(coverage_mode) + "\n");
  return *program;
}

const Program& WedgeTermPrograms::variant_for(const GpuScene& scene, std::uint32_t light_index,
                                              const CoverageMode::ForLight& mode) {
  const bool rect = scene.asset->lights[light_index].shape == AssetLightShape::rect;
  return variant(rect ? gpu::light_shape::rect : gpu::light_shape::sphere, mode.shader_mode);
}

void WedgeTermPrograms::build_for(const GpuScene& scene, const CoverageMode& coverage) {
  for (std::uint32_t light = 0; light < scene.asset->lights.size(); ++light)
    variant_for(scene, light,
                coverage.for_light(scene.asset->lights[light], scene.light_tables[light].get()));
}

const Program& WedgeTermPrograms::use(const GpuScene& scene, std::uint32_t light_index,
                                      const CoverageMode& coverage) {
  const AssetLight& light = scene.asset->lights[light_index];
  const bool rect = light.shape == AssetLightShape::rect;
  const CoverageMode::ForLight mode =
      coverage.for_light(light, scene.light_tables[light_index].get());
  const Program& program = variant_for(scene, light_index, mode);
  program.use();
  glUniform3f(program.uniform("light_center"), float(light.position[0]), float(light.position[1]),
              float(light.position[2]));
  glUniform1f(program.uniform("light_radius"), float(light.radius));
  if (rect) set_light_plane_uniforms(program, light);
  if (mode.table != nullptr) mode.table->bind(program);
  return program;
}

}  // namespace wedge::viewer

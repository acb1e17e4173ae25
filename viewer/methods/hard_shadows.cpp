// `hard`: stencil shadow volumes (thesis 3.2 and 3.3). Z-fail (Carmack's reverse) with
// two-sided stencil, so the eye may sit inside a volume; the volumes come from the
// degenerate-quad shadow mesh, extruded in the vertex shader as in thesis 6.5; depth
// clamping keeps the far caps, with the camera's infinite far plane. One pass per light.
#include <glm/gtc/type_ptr.hpp>
#include <memory>

#include "formats/errors.h"
#include "viewer/gl/program.h"
#include "viewer/shadow_method.h"

namespace wedge::viewer {

namespace {

// Thesis 6.5, written for GLSL 4.5: a vertex of a face turned away from the light moves
// along p - light by max(0, range - |p - light|); the others stay, and then their clip
// position is computed exactly as in the geometry pass (invariant), so caps on a lit
// surface fail the depth test the same way everywhere.
const char* const kVolumeVertex = R"(#version 450 core
invariant gl_Position;
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 face_normal;
uniform mat4 view_projection;
uniform vec3 light;
uniform float range;
void main() {
  vec3 away = position - light;
  float distance_to_light = length(away);
  vec3 moved = position;
  if (dot(face_normal, away) >= 0.0 && distance_to_light > 0.0)
    moved = position + away / distance_to_light * max(0.0, range - distance_to_light);
  gl_Position = view_projection * vec4(moved, 1.0);
}
)";

const char* const kVolumeFragment = R"(#version 450 core
void main() {}
)";

// A triangle covering the screen; writes 1 where the stencil test (count 0) passes.
const char* const kLitVertex = R"(#version 450 core
void main() {
  vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* const kLitFragment = R"(#version 450 core
layout(location = 0) out float intensity;
void main() { intensity = 1.0; }
)";

class HardShadows : public ShadowMethod {
 public:
  HardShadows()
      : volume_("hard shadow volume", kVolumeVertex, kVolumeFragment),
        lit_("hard lit pixels", kLitVertex, kLitFragment) {
    glCreateVertexArrays(1, &empty_vertex_array_);
  }
  ~HardShadows() override { glDeleteVertexArrays(1, &empty_vertex_array_); }

  std::string name() const override { return "hard"; }

  void render_light(const GpuScene& scene, const AssetLight& light,
                    const std::vector<std::uint32_t>& casters, const glm::mat4& view_projection,
                    FrameTargets& frame, MethodCounters& counters) override {
    frame.begin_intensity(0.0f);
    // Volumes: no colour or depth writes; a fragment behind the visible surface (depth
    // fails) counts +1 on back faces and -1 on front faces.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    glEnable(GL_DEPTH_CLAMP);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP);
    glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP);
    volume_.use();
    glUniformMatrix4fv(volume_.uniform("view_projection"), 1, GL_FALSE,
                       glm::value_ptr(view_projection));
    glUniform3f(volume_.uniform("light"), float(light.position[0]), float(light.position[1]),
                float(light.position[2]));
    glUniform1f(volume_.uniform("range"), float(scene.extrusion_length(light)));
    for (std::uint32_t mesh : casters) {
      scene.shadow_meshes[mesh].draw();
      ++counters.draw_calls;
      counters.shadow_volume_triangles += size_t(scene.shadow_meshes[mesh].count) / 3;
    }
    glDisable(GL_DEPTH_CLAMP);
    // Lit pixels: stencil count 0.
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    lit_.use();
    glBindVertexArray(empty_vertex_array_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++counters.draw_calls;
    glDisable(GL_STENCIL_TEST);
    glDepthMask(GL_TRUE);
  }

 private:
  Program volume_, lit_;
  GLuint empty_vertex_array_ = 0;
};

}  // namespace

std::unique_ptr<ShadowMethod> make_shadow_method(const std::string& name) {
  if (name == "hard") return std::make_unique<HardShadows>();
  throw UsageError("--method " + name +
                   ": expected hard or reference (the wedge methods are not built yet)");
}

}  // namespace wedge::viewer

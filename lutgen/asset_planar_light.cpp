#include "lutgen/asset_planar_light.h"

namespace wedge {

PlanarLight planar_frame_of(const AssetLight& light) {
  PlanarLight planar;
  planar.center = {light.position[0], light.position[1], light.position[2]};
  planar.u = {light.axis_u[0], light.axis_u[1], light.axis_u[2]};
  planar.v = {light.axis_v[0], light.axis_v[1], light.axis_v[2]};
  planar.half_size = {light.half_size[0], light.half_size[1]};
  return planar;
}

PlanarLight planar_light_of(const AssetLight& light) {
  PlanarLight planar = planar_frame_of(light);
  if (!light.texture.png.empty()) {
    planar.texture_file = light.texture.file_name;
    planar.texture = std::make_shared<const LightTexture>(decode_png_light_texture(
        light.texture.png, "light '" + light.name + "' texture " + light.texture.file_name));
  }
  return planar;
}

Ama4dTable textured_light_table(const AssetLight& light) {
  const PlanarLight planar = planar_light_of(light);
  Ama4dTable table = bake_ama4d(*planar.shape(), kTexturedLightTableSize, PixelStorage::half,
                                Ama4dLayout::sector_triangle);
  table.texture_file = light.texture.file_name;
  table.texture_sha256 = light.texture.sha256;
  return table;
}

}  // namespace wedge

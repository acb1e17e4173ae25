// Open sheets cast as drawn: a window pane, a glass panel, a card or a terrain patch that
// repair cannot close into a solid is thickened into a thin closed slab about its own
// surface, so that every method (and the volumes' extrusion, thesis 3.3.3) sees a closed,
// outward 2-manifold whose shadow is the sheet's, from either side.
#pragma once

#include "formats/mesh_import.h"

namespace wedge::meshprep {

/// The thickness of the slab that stands for the sheet `mesh`: 1/2000 of its box's
/// diagonal, and never under 2^-12 of its largest coordinate (about 500 float steps), so
/// that the slab's two faces and its rim stay apart, and every rim face keeps its area,
/// once the asset stores its positions as floats.
double sheet_slab_thickness(const TriangleMesh& sheet);

/// `sheet` (a consistently oriented 2-manifold, with borders, and no zero-area face, as
/// oriented_sheet() leaves it) with each of its open parts (connected components with a
/// border) thickened into a closed slab: each vertex moved by half of `thickness` along
/// its area-weighted normal to the front face and against it to the back face (turned the
/// other way), and each border edge closed by a rim of two triangles. Its closed parts
/// (the solid pieces of a CAD part that also holds a pane) stay as they are. Faces of the
/// sheet keep their order and winding; then the backs'; then the rims'.
TriangleMesh sheet_slab(const TriangleMesh& sheet, double thickness);

}  // namespace wedge::meshprep

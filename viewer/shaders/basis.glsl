// The one orthonormal basis, as formats/core/geometry.h builds it in C++: (u, v, n)
// right-handed, continuous except where n.z changes sign (Duff, Burgess, Christensen,
// Hery, Kensler, Liani and Villemin, "Building an Orthonormal Basis, Revisited", JCGT
// 2017). Any basis would do for the disk's coverage, which is rotation invariant; one
// rule on both sides lets the GPU test compare projected points directly.
void orthonormal_basis(vec3 n, out vec3 u, out vec3 v) {
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float b = n.x * n.y * a;
  u = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
  v = vec3(b, s + n.y * n.y * a, -n.y);
}

// The one orthonormal basis, as core/geometry.h builds it in C++: (u, v, n) right-handed,
// from the coordinate axis least aligned with n. Any basis would do for the disk's
// coverage, which is rotation invariant; one rule on both sides lets the GPU test compare
// projected points directly.
void orthonormal_basis(vec3 n, out vec3 u, out vec3 v) {
  vec3 axis = abs(n.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0);
  u = normalize(cross(n, axis));
  v = cross(n, u);
}

#version 330 core
// Faces of a tetrahedral mesh: three vertices per triangle, in order (a
// non-indexed draw), so gl_VertexID % 3 says which corner a vertex is and
// gives the barycentric coordinates the wireframe is drawn from.
layout(location = 0) in vec3 aPosition; // relative to the mesh's origin
layout(location = 1) in vec3 aNormal;   // the face's, out of its tet
layout(location = 2) in float aValue;

uniform mat4 uModelView; // a rigid motion: normals transform with its rotation
uniform mat4 uProjection;

out vec3 vPosition; // view space
flat out vec3 vNormal;
flat out float vValue;
out vec3 vBarycentric;

void main() {
  vec4 p = uModelView * vec4(aPosition, 1.0);
  vPosition = p.xyz;
  vNormal = mat3(uModelView) * aNormal;
  vValue = aValue;
  int corner = gl_VertexID % 3;
  vBarycentric = vec3(corner == 0, corner == 1, corner == 2);
  gl_Position = uProjection * p;
}

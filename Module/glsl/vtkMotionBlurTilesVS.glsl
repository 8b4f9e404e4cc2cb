//VTK::System::Dec
// vtkMotionBlurTilesVS.glsl: the motion blur is drawn as one quad per tile
// of the velocity maxima, with no vertex buffer (gl_VertexID: six vertices
// a tile). Tiles whose 3 x 3 neighbourhood moves by less than half a pixel
// are moved outside the clip volume, so they are not rasterised at all:
// their pixels keep the delegate's frame untouched and cost nothing (an
// early return in the fragment shader would not save the gather on a
// software rasteriser, which runs the loop for every lane).

uniform sampler2D neighbourMaxTexture;
uniform ivec2 tiles;   // the tile grid
uniform int tileSize;  // pixels a tile side
uniform vec2 size;     // the viewport in pixels

out vec2 texCoord;
flat out vec2 tileMotion; // the neighbourhood's largest blur vector

void main()
{
  const ivec2 corners[6] =
    ivec2[6](ivec2(0, 0), ivec2(1, 0), ivec2(1, 1), ivec2(0, 0), ivec2(1, 1), ivec2(0, 1));
  int index = gl_VertexID / 6;
  ivec2 tile = ivec2(index % tiles.x, index / tiles.x);
  tileMotion = texelFetch(neighbourMaxTexture, tile, 0).rg;
  texCoord = vec2((tile + corners[gl_VertexID % 6]) * tileSize) / size;
  gl_Position = dot(tileMotion, tileMotion) < 0.25 ? vec4(2.0, 2.0, 2.0, 1.0)
                                                   : vec4(texCoord * 2.0 - 1.0, 0.0, 1.0);
}

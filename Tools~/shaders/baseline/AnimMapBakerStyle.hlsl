// Benchmark baseline only (never shipped): a vertex stage written the AnimMapBaker way,
// as the seed article shows it: RGBAHalf map, the system vertex id, one fetch, no remap,
// no frame blending. It is what the package's shaders are compared against.
#include "UnityCG.cginc"

sampler2D _AnimMap;
float4 _AnimMap_TexelSize;
float _AnimLen;

struct Attributes
{
    float4 vertex : POSITION;
};

float4 vert(Attributes input, uint vid : SV_VertexID) : SV_POSITION
{
    float f = _Time.y / _AnimLen;
    f = frac(f);
    float x = (vid + 0.5) * _AnimMap_TexelSize.x;
    float4 pos = tex2Dlod(_AnimMap, float4(x, f, 0, 0));
    return UnityObjectToClipPos(pos);
}

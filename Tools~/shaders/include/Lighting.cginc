// Test-only stub of the Built-in RP's Lighting.cginc (and UnityLightingCommon.cginc): the pixel
// light's colour.
#ifndef LIGHTING_INCLUDED
#define LIGHTING_INCLUDED

#include "UnityCG.cginc"

float4 _LightColor0;

#endif

// Test-only stand-in for the one file of com.unity.render-pipelines.universal-config that URP 17
// includes (ShaderLibrary/Input.hlsl:6, Fog.hlsl:3). That package is not in ../shared/unity-srp.
// It holds URP's configurable shader constants; these are its defaults (the light limits of
// UniversalRenderPipeline.maxVisibleAdditionalLights; dynamic-branch fog left off, so Fog.hlsl
// keeps multi_compile_fog). See Tools~/shaders/README.md.
#ifndef GPUANIM_STAND_IN_UNIVERSAL_CONFIG
#define GPUANIM_STAND_IN_UNIVERSAL_CONFIG

#define MAX_VISIBLE_LIGHT_COUNT_LOW_END_MOBILE (16)
#define MAX_VISIBLE_LIGHT_COUNT_MOBILE (32)
#define MAX_VISIBLE_LIGHT_COUNT_DESKTOP (256)

#endif

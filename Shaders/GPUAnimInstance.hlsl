// GPU Anim Baker: the per-instance properties (GPUAnimPlayer writes them per renderer) for shaders
// whose material values sit in UnityPerMaterial: the URP shaders' inputs and the Shader Graph node.
// In instanced variants they come from Unity's array-of-structs instancing buffer, whose members do
// not clash with the UnityPerMaterial names; otherwise from the value given (the material's). The
// Built-in RP shaders declare the same buffer through Unity's macros, which declare the material
// uniforms themselves when not instanced (GPUAnimUnlitBuiltin.cginc, GPUAnimLitBuiltin.cginc).
// Included after Unity's instancing macros (URP's Core.hlsl).

#ifndef GPUANIMBAKER_INSTANCE_HLSL
#define GPUANIMBAKER_INSTANCE_HLSL

#ifdef UNITY_INSTANCING_ENABLED
UNITY_INSTANCING_BUFFER_START(GPUAnimInstance)
    UNITY_DEFINE_INSTANCED_PROP(float4, _AnimClip)
    UNITY_DEFINE_INSTANCED_PROP(float, _AnimLength)
    UNITY_DEFINE_INSTANCED_PROP(float4, _AnimTime)
    UNITY_DEFINE_INSTANCED_PROP(float4, _AnimFade)
    UNITY_DEFINE_INSTANCED_PROP(float4, _AnimClipFrom)
    UNITY_DEFINE_INSTANCED_PROP(float4, _AnimTimeFrom)
UNITY_INSTANCING_BUFFER_END(GPUAnimInstance)
#define GPUANIM_INSTANCE_OR(name, value) UNITY_ACCESS_INSTANCED_PROP(GPUAnimInstance, name)
#else
#define GPUANIM_INSTANCE_OR(name, value) value
#endif

// A per-instance property by its name: the instance's, or the material's of the same name.
#define GPUANIM_INSTANCE(name) GPUANIM_INSTANCE_OR(name, name)

#endif // GPUANIMBAKER_INSTANCE_HLSL

// Test-only: what Unity's shader compiler predefines or HLSLSupport.cginc provides.
#ifndef GPUANIM_TEST_HLSL_SUPPORT_STUB
#define GPUANIM_TEST_HLSL_SUPPORT_STUB

#define fixed half
#define fixed2 half2
#define fixed3 half3
#define fixed4 half4
#define UNITY_REVERSED_Z 0
#define UNITY_NEAR_CLIP_VALUE (-1.0)
#define CBUFFER_START(name) cbuffer name {
#define CBUFFER_END };

// Instancing (UnityInstancing.cginc / Core RP UnityInstancing.hlsl), without stereo.
#ifdef UNITY_INSTANCING_ENABLED
    #define UNITY_INSTANCED_ARRAY_SIZE 2
    #define UNITY_VERTEX_INPUT_INSTANCE_ID uint instanceID : SV_InstanceID;
    static uint unity_InstanceID;
    #define UNITY_SETUP_INSTANCE_ID(input) unity_InstanceID = input.instanceID;
    #define UNITY_INSTANCING_BUFFER_START(buf) cbuffer UnityInstancing_##buf {
    #define UNITY_INSTANCING_BUFFER_END(arr) };
    #define UNITY_DEFINE_INSTANCED_PROP(type, var) type var[UNITY_INSTANCED_ARRAY_SIZE];
    #define UNITY_ACCESS_INSTANCED_PROP(arr, var) var[unity_InstanceID]
#else
    #define UNITY_VERTEX_INPUT_INSTANCE_ID
    #define UNITY_SETUP_INSTANCE_ID(input)
    #define UNITY_INSTANCING_BUFFER_START(buf) cbuffer buf {
    #define UNITY_INSTANCING_BUFFER_END(arr) };
    #define UNITY_DEFINE_INSTANCED_PROP(type, var) type var;
    #define UNITY_ACCESS_INSTANCED_PROP(arr, var) var
#endif
#define UNITY_VERTEX_OUTPUT_STEREO
#define UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(output)

#endif

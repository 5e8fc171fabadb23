using UnityEditor;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>Reads the player settings the build guard checks.</summary>
    static class PlayerMeshSettingsReader
    {
        const string SettingsPath = "ProjectSettings/ProjectSettings.asset";

        /// <summary>
        /// PlayerSettings has no public accessor for Vertex Compression in 2019.4 or 6; it is the serialized
        /// property the Player Settings inspector edits (VertexChannelCompressionMask).
        /// </summary>
        public static PlayerMeshSettings Read()
        {
            var settings = new PlayerMeshSettings
            {
                StripUnusedMeshComponents = PlayerSettings.stripUnusedMeshComponents,
                CompressionSkipsReadableMeshes = CompressionSkipsReadableMeshes
            };
            foreach (var asset in AssetDatabase.LoadAllAssetsAtPath(SettingsPath))
            {
                if (!(asset is PlayerSettings)) continue;
                var mask = new SerializedObject(asset).FindProperty("VertexChannelCompressionMask");
                if (mask != null) settings.VertexCompressionMask = mask.intValue;
            }
            if (!settings.VertexCompressionMask.HasValue)
                Debug.LogWarning("GPU Anim Baker: could not read Player Settings > Vertex Compression, so the build guard did not check it; " +
                                 "if TexCoord2 is ticked, a baked mesh with more than 2049 vertices saved with Read/Write off would lose its vertex ids");
            return settings;
        }

        /// <summary>
        /// Whether Vertex Compression leaves a Read/Write-enabled mesh alone, by what Unity's manual says:
        /// Unity 6 "Configure vertex compression" (and the mesh-compression page since 2021.2): "The mesh
        /// must have its Read/Write Enabled property disabled", else "Unity does not apply vertex
        /// compression to that mesh". The 2019.4 manual's Player Settings page describes Vertex Compression
        /// per channel without that rule, and the rule is native code UnityCsReference does not show, so
        /// before 2021.2 the guard takes the safe side: every mesh is compressed.
        /// </summary>
        const bool CompressionSkipsReadableMeshes =
#if UNITY_2021_2_OR_NEWER
            true;
#else
            false;
#endif
    }
}

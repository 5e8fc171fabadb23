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
            var settings = new PlayerMeshSettings { StripUnusedMeshComponents = PlayerSettings.stripUnusedMeshComponents };
            foreach (var asset in AssetDatabase.LoadAllAssetsAtPath(SettingsPath))
            {
                if (!(asset is PlayerSettings)) continue;
                var mask = new SerializedObject(asset).FindProperty("VertexChannelCompressionMask");
                if (mask != null) settings.VertexCompressionMask = mask.intValue;
            }
            if (!settings.VertexCompressionMask.HasValue)
                Debug.LogWarning("GPU Anim Baker: could not read Player Settings > Vertex Compression; check that TexCoord2 is not ticked " +
                                 "if a baked mesh has more than 2048 vertices");
            return settings;
        }
    }
}

using UnityEditor;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// Writes the baked prefab: a MeshFilter and MeshRenderer with the baked mesh and materials. A
    /// re-bake edits the existing prefab's contents, so its GUID, its components' file IDs (and the
    /// overrides scenes hold on them) and anything an artist added are kept.
    /// </summary>
    static class PrefabBuilder
    {
        public static GameObject Save(string path, OutputAction action, string name, Mesh mesh, Material[] materials,
            GPUAnimData data, Vector3 rootScale)
        {
            var update = action == OutputAction.Update;
            var root = update ? PrefabUtility.LoadPrefabContents(path) : new GameObject(name);
            try
            {
                var filter = root.GetComponent<MeshFilter>();
                if (filter == null) filter = root.AddComponent<MeshFilter>();
                filter.sharedMesh = mesh;
                var renderer = root.GetComponent<MeshRenderer>();
                if (renderer == null) renderer = root.AddComponent<MeshRenderer>();
                renderer.sharedMaterials = materials;
                if (!update) root.transform.localScale = rootScale;
                AttachPlayer(root, data);
                return PrefabUtility.SaveAsPrefabAsset(root, path);
            }
            finally
            {
                if (update) PrefabUtility.UnloadPrefabContents(root);
                else Object.DestroyImmediate(root);
            }
        }

        /// <summary>Adds a GPUAnimPlayer (if the root has none) playing <paramref name="data"/>, so the prefab plays as it is.</summary>
        static void AttachPlayer(GameObject root, GPUAnimData data)
        {
            var player = root.GetComponent<GPUAnimPlayer>();
            if (player == null) player = root.AddComponent<GPUAnimPlayer>();
            player.Data = data;
        }
    }
}

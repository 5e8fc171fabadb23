using UnityEditor;
using UnityEditor.SceneManagement;
using UnityEngine;
using UnityEngine.SceneManagement;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// Writes the baked prefab: a MeshFilter and MeshRenderer with the baked mesh and materials. A
    /// re-bake edits the existing prefab's contents, so its GUID, its components' file IDs (and the
    /// overrides scenes hold on them) and anything an artist added are kept. Neither path touches the
    /// open scenes: a re-bake edits the contents Unity loads into its own preview scene, and a first bake
    /// builds the root in a preview scene of its own, so the user's scene is never dirtied.
    /// </summary>
    static class PrefabBuilder
    {
        public static GameObject Save(string path, OutputAction action, string name, Mesh mesh, Material[] materials,
            GPUAnimData data, Vector3 rootScale)
        {
            if (action == OutputAction.Update)
            {
                var contents = PrefabUtility.LoadPrefabContents(path);
                try
                {
                    Fill(contents, mesh, materials, data);
                    return PrefabUtility.SaveAsPrefabAsset(contents, path);
                }
                finally
                {
                    PrefabUtility.UnloadPrefabContents(contents);
                }
            }

            var scene = EditorSceneManager.NewPreviewScene();
            GameObject root = null;
            try
            {
                root = NewRootIn(scene, name);
                root.transform.localScale = rootScale;
                Fill(root, mesh, materials, data);
                return PrefabUtility.SaveAsPrefabAsset(root, path);
            }
            finally
            {
                if (root != null) Object.DestroyImmediate(root);
                EditorSceneManager.ClosePreviewScene(scene);
            }
        }

        /// <summary>
        /// A plain, empty GameObject in <paramref name="scene"/> that never was in the active scene: `new
        /// GameObject` would be created there (and dirty it). It is made hidden and unsaved, as Unity's own
        /// preview scenes make theirs, moved, then given plain flags, so what is saved is what `new
        /// GameObject(name)` held: a Transform at the origin, layer 0, untagged, active.
        /// </summary>
        static GameObject NewRootIn(Scene scene, string name)
        {
            var root = EditorUtility.CreateGameObjectWithHideFlags(name, HideFlags.HideAndDontSave);
            SceneManager.MoveGameObjectToScene(root, scene);
            root.hideFlags = HideFlags.None;
            root.transform.hideFlags = HideFlags.None;
            return root;
        }

        static void Fill(GameObject root, Mesh mesh, Material[] materials, GPUAnimData data)
        {
            var filter = root.GetComponent<MeshFilter>();
            if (filter == null) filter = root.AddComponent<MeshFilter>();
            filter.sharedMesh = mesh;
            var renderer = root.GetComponent<MeshRenderer>();
            if (renderer == null) renderer = root.AddComponent<MeshRenderer>();
            renderer.sharedMaterials = materials;
            AttachPlayer(root, data);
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

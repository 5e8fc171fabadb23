using UnityEditor;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>The bake window's one-click "Normalize import settings": marks a model for the import rules and re-imports it.</summary>
    static class ModelNormalizer
    {
        /// <summary>
        /// The model file behind <paramref name="source"/>: itself when it is a model, else the model
        /// that holds its first skinned mesh (for a prefab made from a model); null when there is none.
        /// </summary>
        public static string ModelPathOf(GameObject source)
        {
            var path = AssetDatabase.GetAssetPath(source);
            if (AssetImporter.GetAtPath(path) is ModelImporter) return path;
            foreach (var renderer in source.GetComponentsInChildren<SkinnedMeshRenderer>(true))
            {
                if (renderer.sharedMesh == null) continue;
                var meshPath = AssetDatabase.GetAssetPath(renderer.sharedMesh);
                if (AssetImporter.GetAtPath(meshPath) is ModelImporter) return meshPath;
            }
            return null;
        }

        /// <summary>Marks the model at <paramref name="modelPath"/> and re-imports it, so the import rules apply (and log) their changes.</summary>
        public static void Normalize(string modelPath)
        {
            if (!(AssetImporter.GetAtPath(modelPath) is ModelImporter))
                throw new BakeException(modelPath, "is not a model file (FBX, DAE, ...); normalize the model the prefab was made from");
            if (!OutputNames.IsUnderAssets(modelPath))
                throw new BakeException(modelPath, "is in a read-only package; copy the model into Assets/ and normalize the copy");
            var scope = ImportRuleSettings.Load();
            // Saving a new mark re-imports the model; one marked already is re-imported here, so the rules
            // apply again after a hand edit of its settings.
            if (scope.Mark(AssetDatabase.AssetPathToGUID(modelPath))) ImportRuleSettings.Save(scope);
            else AssetDatabase.ImportAsset(modelPath, ImportAssetOptions.ForceUpdate);
        }

        [MenuItem("Tools/GPU Anim Baker/Normalize Import Settings of Selected Models")]
        static void NormalizeSelected()
        {
            foreach (var selected in Selection.objects)
            {
                var asset = selected as GameObject;
                var model = asset != null ? ModelPathOf(asset) : null;
                if (model == null) continue;
                try
                {
                    Normalize(model);
                }
                catch (BakeException e)
                {
                    Debug.LogError("GPU Anim Baker: " + e.OneLine);
                }
            }
        }

        /// <summary>Adds a folder to the import rules' scope and re-imports the models in it.</summary>
        public static void AddFolder(string folder)
        {
            var scope = ImportRuleSettings.Load();
            if (scope.AddFolder(folder)) ImportRuleSettings.Save(scope);
        }
    }
}

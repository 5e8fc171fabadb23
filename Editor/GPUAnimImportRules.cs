using UnityEditor;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// Enforces the import settings GPU baking needs (Legacy, no compression; see <see cref="ImportRules"/>)
    /// on the models chosen for it, and logs each change. Opt-in: a model outside
    /// <see cref="ImportRuleSettings"/>' folders and marks is never touched.
    /// </summary>
    sealed class GPUAnimImportRules : AssetPostprocessor
    {
        public override uint GetVersion() => 1;

        void OnPreprocessModel()
        {
            var importer = assetImporter as ModelImporter;
            if (importer == null) return;
            if (!ImportRuleSettings.Load().Covers(assetPath, AssetDatabase.AssetPathToGUID(assetPath))) return;
            foreach (var change in ImportRules.Changes(StateOf(importer)))
            {
                Apply(importer, change.Setting);
                Debug.Log(ImportRules.Describe(assetPath, change));
            }
        }

        /// <summary>The importer's values as the core reads them.</summary>
        internal static ModelImportState StateOf(ModelImporter importer) => new ModelImportState
        {
            ImportAnimation = importer.importAnimation,
            AnimationType = importer.animationType.ToString(),
            AnimationCompression = importer.animationCompression.ToString(),
            OptimizeGameObjects = importer.optimizeGameObjects
        };

        static void Apply(ModelImporter importer, ImportSetting setting)
        {
            switch (setting)
            {
                case ImportSetting.ImportAnimation: importer.importAnimation = true; break;
                case ImportSetting.AnimationType: importer.animationType = ModelImporterAnimationType.Legacy; break;
                case ImportSetting.AnimationCompression: importer.animationCompression = ModelImporterAnimationCompression.Off; break;
                case ImportSetting.OptimizeGameObjects: importer.optimizeGameObjects = false; break;
            }
        }
    }
}

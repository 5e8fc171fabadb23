using System;
using UnityEditor;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// Enforces the import settings GPU baking needs (Legacy, no compression; see <see cref="ImportRules"/>)
    /// on the models chosen for it, and logs each change. Opt-in: a model outside
    /// <see cref="ImportRuleSettings"/>' folders and marks is never touched.
    /// <para>
    /// It runs in OnPreprocessAsset, not OnPreprocessModel, and has no version: Unity then keeps it out
    /// of the model importer's static dependency hash (2019.4: only model callbacks with a non-zero
    /// version count; Unity 6: a postprocessor whose only callback is OnPreprocessAsset is no static
    /// dependency), so installing, upgrading or removing the package re-imports no model. What the
    /// rules decide for a model is tied to it by a custom dependency instead (<see cref="ImportRuleDependency"/>).
    /// </para>
    /// </summary>
    sealed class GPUAnimImportRules : AssetPostprocessor
    {
        void OnPreprocessAsset()
        {
            var importer = assetImporter as ModelImporter;
            if (importer == null) return;
            var guid = AssetDatabase.AssetPathToGUID(assetPath);
            // Asset Pipeline v1 (2019.4 projects that kept it) has no import context: no dependency.
            if (context != null)
                foreach (var name in ImportRuleDependency.NamesOf(assetPath, guid))
                    context.DependsOnCustomDependency(name);
            if (!ImportRuleSettings.Load().Covers(assetPath, guid)) return;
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

    /// <summary>
    /// Registers the scope's <see cref="ImportRuleDependency"/> names on every domain load (as Unity's own
    /// postprocessor dependencies are registered), whenever the window saves the scope, and when the
    /// settings file changes on disk (a teammate's change pulled through version control): the file is
    /// checked every two seconds outside Play mode, and a change re-registers and refreshes, so the
    /// models under the entries that changed re-import.
    /// </summary>
    static class ImportRuleDependencies
    {
        static readonly TimeSpan CheckInterval = TimeSpan.FromSeconds(2);
        static DateTime lastCheck;
        static string registeredText;

        [InitializeOnLoadMethod]
        static void Initialize()
        {
            Register();
            EditorApplication.update += CheckFile;
        }

        /// <summary>Registers the names of the scope on disk, and only those.</summary>
        public static void Register()
        {
            registeredText = ImportRuleSettings.ReadText();
            var scope = ImportRuleSettings.Parse(registeredText);
            var value = Hash128.Compute(ImportRuleDependency.RuledValue);
#if UNITY_2020_2_OR_NEWER
            AssetDatabase.UnregisterCustomDependencyPrefixFilter(ImportRuleDependency.Prefix);
            foreach (var name in ImportRuleDependency.Registered(scope)) AssetDatabase.RegisterCustomDependency(name, value);
#else
            UnityEditor.Experimental.AssetDatabaseExperimental.UnregisterCustomDependencyPrefixFilter(ImportRuleDependency.Prefix);
            foreach (var name in ImportRuleDependency.Registered(scope))
                UnityEditor.Experimental.AssetDatabaseExperimental.RegisterCustomDependency(name, value);
#endif
        }

        static void CheckFile()
        {
            var now = DateTime.UtcNow;
            if (EditorApplication.isPlayingOrWillChangePlaymode || now - lastCheck < CheckInterval) return;
            lastCheck = now;
            if (ImportRuleSettings.ReadText() == registeredText) return;
            Register();
            AssetDatabase.Refresh();
        }
    }
}

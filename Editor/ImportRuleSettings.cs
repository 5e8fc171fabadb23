using System.IO;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// The import rules' scope, kept in ProjectSettings/GPUAnimBakerSettings.json (commit it). A plain
    /// file rather than an asset in Assets/, so the import rules can read it while models import, even
    /// on a fresh clone where no asset has been imported yet.
    /// </summary>
    static class ImportRuleSettings
    {
        public const string Path = "ProjectSettings/GPUAnimBakerSettings.json";

        /// <summary>The scope on disk; empty (nothing in scope) when the file is missing or unreadable.</summary>
        public static ImportScope Load()
        {
            if (!File.Exists(Path)) return new ImportScope();
            try
            {
                return JsonUtility.FromJson<ImportScope>(File.ReadAllText(Path)) ?? new ImportScope();
            }
            catch (System.ArgumentException e)
            {
                Debug.LogWarning($"GPU Anim Baker: {Path} is not valid JSON ({e.Message}); no model is in the import rules' scope until it is fixed");
                return new ImportScope();
            }
        }

        public static void Save(ImportScope scope) => File.WriteAllText(Path, JsonUtility.ToJson(scope, true) + "\n");
    }
}

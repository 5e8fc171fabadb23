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
        public static ImportScope Load() => Parse(ReadText());

        /// <summary>The settings file's text; "" when there is none or it cannot be read.</summary>
        public static string ReadText()
        {
            try
            {
                return File.Exists(Path) ? File.ReadAllText(Path) : "";
            }
            catch (IOException)
            {
                return "";
            }
        }

        public static ImportScope Parse(string text)
        {
            if (string.IsNullOrEmpty(text)) return new ImportScope();
            try
            {
                return JsonUtility.FromJson<ImportScope>(text) ?? new ImportScope();
            }
            catch (System.ArgumentException e)
            {
                Debug.LogWarning($"GPU Anim Baker: {Path} is not valid JSON ({e.Message}); no model is in the import rules' scope until it is fixed");
                return new ImportScope();
            }
        }

        /// <summary>
        /// Writes the scope and applies it: registers its import dependencies and re-imports the models under
        /// the entries added or removed (a removed folder's models go back to their own import settings).
        /// </summary>
        public static void Save(ImportScope scope)
        {
            File.WriteAllText(Path, JsonUtility.ToJson(scope, true) + "\n");
            ImportRuleDependencies.Apply();
        }
    }
}

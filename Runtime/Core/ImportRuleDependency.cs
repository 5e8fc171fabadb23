using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>
    /// The custom import dependencies that tie models to the import rules' scope
    /// (ProjectSettings/GPUAnimBakerSettings.json). Each model declares <see cref="NamesOf"/>: one name for
    /// its own mark and one for each folder above it. The Editor registers <see cref="Registered"/>, the
    /// names of the scope's entries, each with the value <see cref="RuledValue"/>, and nothing else. So a
    /// model outside the scope depends only on names nobody registers and never re-imports because of
    /// the package (installing, upgrading or removing it, or a change to another part of the scope);
    /// adding or removing a folder or a mark re-imports the models under that entry. Engine-free: the
    /// Unity glue declares and registers the names.
    /// </summary>
    internal static class ImportRuleDependency
    {
        public const string Prefix = "GPUAnimBaker/ImportRules/";

        /// <summary>
        /// The rules' own version: raise it when <see cref="ImportRules"/> enforces something new, so the
        /// models in the scope (and only they) re-import after an upgrade.
        /// </summary>
        public const int RulesVersion = 1;

        /// <summary>The text whose hash every registered name carries.</summary>
        public static string RuledValue => "ruled by version " + RulesVersion;

        /// <summary>The name of a model's mark (by GUID).</summary>
        public static string MarkName(string guid) => Prefix + "model/" + guid;

        /// <summary>
        /// The name of a folder. Lower case, because the scope matches folders case-insensitively while
        /// dependency names are compared exactly.
        /// </summary>
        public static string FolderName(string folder) => Prefix + "folder/" + OutputNames.ToAssetPath(folder).ToLowerInvariant();

        /// <summary>The names the model at <paramref name="assetPath"/> (GUID <paramref name="guid"/>) depends on.</summary>
        public static List<string> NamesOf(string assetPath, string guid)
        {
            var names = new List<string>();
            if (!string.IsNullOrEmpty(guid)) names.Add(MarkName(guid));
            var path = OutputNames.ToAssetPath(assetPath);
            for (var slash = path.IndexOf('/'); slash > 0; slash = path.IndexOf('/', slash + 1))
                names.Add(FolderName(path.Substring(0, slash)));
            return names;
        }

        /// <summary>
        /// The entries of <paramref name="after"/> that <paramref name="before"/> lacks and those it had that
        /// <paramref name="after"/> lacks (folders compared as the scope compares them): the models under them
        /// are the ones to re-import. A model imported before it declared its dependencies (before the package
        /// was installed) re-imports only this way. No <paramref name="before"/> (never applied on this
        /// machine) makes every entry of <paramref name="after"/> a change.
        /// </summary>
        public static ImportScope Changes(ImportScope before, ImportScope after)
        {
            before = before ?? new ImportScope();
            var changes = new ImportScope();
            foreach (var pair in new[] { new[] { before, after }, new[] { after, before } })
            {
                var other = new HashSet<string>(Registered(pair[0]), StringComparer.Ordinal);
                foreach (var folder in pair[1].Folders)
                    if (OutputNames.ToAssetPath(folder).Length > 0 && !other.Contains(FolderName(folder)) &&
                        !changes.Folders.Exists(f => FolderName(f) == FolderName(folder)))
                        changes.Folders.Add(OutputNames.ToAssetPath(folder));
                foreach (var guid in pair[1].MarkedModels)
                    if (!string.IsNullOrEmpty(guid) && !other.Contains(MarkName(guid)) && !changes.MarkedModels.Contains(guid))
                        changes.MarkedModels.Add(guid);
            }
            return changes;
        }

        /// <summary>The names the Editor registers for <paramref name="scope"/>, each with <see cref="RuledValue"/>.</summary>
        public static List<string> Registered(ImportScope scope)
        {
            var names = new SortedSet<string>(StringComparer.Ordinal);
            foreach (var guid in scope.MarkedModels)
                if (!string.IsNullOrEmpty(guid)) names.Add(MarkName(guid));
            foreach (var folder in scope.Folders)
                if (OutputNames.ToAssetPath(folder).Length > 0) names.Add(FolderName(folder));
            return new List<string>(names);
        }
    }
}

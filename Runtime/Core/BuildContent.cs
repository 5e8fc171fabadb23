using System;

namespace GPUAnimBaker
{
    /// <summary>Path rules for what a player build contains, engine-free (the Editor gathers the paths).</summary>
    internal static class BuildContent
    {
        /// <summary>
        /// Whether an asset path names a project asset the build could hold: under Assets/ or Packages/.
        /// Addressables' special entries ("*/Resources/", "Scenes In Build") and empty paths do not.
        /// </summary>
        public static bool IsAssetPath(string path) =>
            !string.IsNullOrEmpty(path) && (path.StartsWith("Assets/", StringComparison.Ordinal) || path.StartsWith("Packages/", StringComparison.Ordinal));

        /// <summary>
        /// Whether the asset at <paramref name="path"/> lies in a Resources folder a player build
        /// includes whole: a folder named Resources anywhere under Assets/ or a package, but not one
        /// inside an Editor folder (editor-only). The folder itself is not an asset.
        /// </summary>
        public static bool IsInResourcesFolder(string path)
        {
            if (!IsAssetPath(path)) return false;
            var parts = path.Split('/');
            // The last part is the asset's own name: a folder named Resources is not inside one.
            for (var i = 1; i < parts.Length - 1; i++)
            {
                if (string.Equals(parts[i], "Editor", StringComparison.OrdinalIgnoreCase)) return false;
                if (string.Equals(parts[i], "Resources", StringComparison.OrdinalIgnoreCase)) return true;
            }
            return false;
        }
    }
}

using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>
    /// Which models the import rules touch (opt-in): those under a listed folder and those marked
    /// by the bake window's "Normalize import settings". Every other model is never touched.
    /// Public fields so Unity's JsonUtility can store it in the project's settings file.
    /// </summary>
    [Serializable]
    internal sealed class ImportScope
    {
        /// <summary>Project folders, for example <c>Assets/Characters/Baked</c>; a folder covers everything below it.</summary>
        public List<string> Folders = new List<string>();

        /// <summary>GUIDs of single models marked for GPU baking.</summary>
        public List<string> MarkedModels = new List<string>();

        /// <summary>Whether the model at <paramref name="assetPath"/> (GUID <paramref name="guid"/>) is chosen for GPU baking.</summary>
        public bool Covers(string assetPath, string guid)
        {
            if (!string.IsNullOrEmpty(guid) && MarkedModels.Contains(guid)) return true;
            var path = OutputNames.ToAssetPath(assetPath);
            foreach (var folder in Folders)
            {
                var f = OutputNames.ToAssetPath(folder);
                if (f.Length > 0 && path.StartsWith(f + "/", StringComparison.OrdinalIgnoreCase)) return true;
            }
            return false;
        }

        /// <summary>Adds a folder; false when it is already covered. Throws for a folder outside Assets.</summary>
        public bool AddFolder(string folder)
        {
            var f = OutputNames.ToAssetPath(folder);
            if (f != "Assets" && !OutputNames.IsUnderAssets(f))
                throw new BakeException(folder, "is not a folder of Assets/; import rules apply to models in Assets/ (packages are read-only)");
            foreach (var existing in Folders)
                if (string.Equals(OutputNames.ToAssetPath(existing), f, StringComparison.OrdinalIgnoreCase)) return false;
            Folders.Add(f);
            return true;
        }

        public bool RemoveFolder(string folder) =>
            Folders.RemoveAll(f => string.Equals(OutputNames.ToAssetPath(f), OutputNames.ToAssetPath(folder), StringComparison.OrdinalIgnoreCase)) > 0;

        /// <summary>Marks one model (by GUID); false when it already was.</summary>
        public bool Mark(string guid)
        {
            if (string.IsNullOrEmpty(guid)) throw new ArgumentException("a model GUID is needed", nameof(guid));
            if (MarkedModels.Contains(guid)) return false;
            MarkedModels.Add(guid);
            return true;
        }

        public bool Unmark(string guid) => MarkedModels.Remove(guid);
    }
}

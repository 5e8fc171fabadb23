using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>
    /// The record of what a bake created: its source and every output by path and GUID. The data
    /// asset holds it, so a re-bake knows which files it may update in place.
    /// </summary>
    internal sealed class BakeLedger
    {
        public string SourcePath = "";
        public string SourceGuid = "";
        public readonly List<string> Paths = new List<string>();
        public readonly List<string> Guids = new List<string>();

        public void Add(string path, string guid)
        {
            Paths.Add(path);
            Guids.Add(guid);
        }

        /// <summary>Whether the asset with <paramref name="guid"/> was recorded at <paramref name="path"/>.</summary>
        public bool Owns(string path, string guid)
        {
            if (string.IsNullOrEmpty(guid)) return false;
            for (var i = 0; i < Paths.Count; i++)
                if (string.Equals(Paths[i], path, StringComparison.OrdinalIgnoreCase) && Guids[i] == guid) return true;
            return false;
        }
    }
}

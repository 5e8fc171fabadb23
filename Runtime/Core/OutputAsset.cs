namespace GPUAnimBaker
{
    /// <summary>One asset a bake writes: its kind, project path and index among assets of its kind.</summary>
    internal readonly struct OutputAsset
    {
        public readonly OutputKind Kind;

        /// <summary>Project-relative path with forward slashes, for example <c>Assets/Models/Fox/Fox_AnimMesh.asset</c>.</summary>
        public readonly string Path;

        /// <summary>Map: index of the map set; Material: index of the source material; otherwise 0.</summary>
        public readonly int Index;

        /// <summary>Map: file of the map set (0, or 1 for the low bytes of rgb24x2); otherwise 0.</summary>
        public readonly int File;

        public OutputAsset(OutputKind kind, string path, int index = 0, int file = 0)
        {
            Kind = kind;
            Path = path;
            Index = index;
            File = file;
        }
    }
}

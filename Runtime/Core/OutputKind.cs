namespace GPUAnimBaker
{
    /// <summary>What an asset a bake writes is for.</summary>
    internal enum OutputKind
    {
        /// <summary>A map texture (one file of a map set).</summary>
        Map,
        Mesh,
        /// <summary>A material made from one source material.</summary>
        Material,
        /// <summary>The data asset: clip table, maps, sampler params and the record of what the bake made.</summary>
        Data,
        Prefab
    }
}

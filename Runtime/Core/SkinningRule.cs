using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>
    /// How many bones skin each vertex in a bake. BakeMesh skins with the renderer's quality, and a
    /// renderer left at Auto follows the Editor's current quality level (1 or 2 bones on mobile-style
    /// levels), so the same model would bake differently on two machines. The bake therefore sets
    /// Auto renderers to 4 bones and keeps a quality the model sets itself.
    /// </summary>
    internal static class SkinningRule
    {
        /// <summary>Unity's SkinQuality.Auto.</summary>
        public const int Auto = 0;

        /// <summary>The bones per vertex a renderer of <paramref name="quality"/> (Unity's SkinQuality value) is baked with.</summary>
        public static int BakedBones(int quality) => quality == Auto ? 4 : quality;

        /// <summary>The plan's line: the bones the renderers are baked with, and where they come from.</summary>
        public static string Describe(IList<int> qualities)
        {
            if (qualities == null || qualities.Count == 0) return "Skinning: no skinned renderer";
            var auto = 0;
            var bones = new SortedSet<int>();
            foreach (var quality in qualities)
            {
                if (quality == Auto) auto++;
                bones.Add(BakedBones(quality));
            }
            var list = string.Join(" or ", new List<int>(bones).ConvertAll(b => b.ToString()).ToArray());
            var source = auto == qualities.Count ? "the renderers use Auto, baked at 4 whatever the quality level"
                : auto == 0 ? "as the model sets them" : $"{auto} renderer(s) at Auto baked at 4, the others as the model sets them";
            return $"Skinning: {list} bones per vertex ({source})";
        }
    }
}

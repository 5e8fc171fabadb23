using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>Player settings that can corrupt the vertex ids of a baked mesh.</summary>
    public sealed class PlayerMeshSettings
    {
        /// <summary>Player Settings > Vertex Compression, with Unity's VertexChannelCompressionFlags bits; null when it cannot be read (not checked then).</summary>
        public int? VertexCompressionMask;

        /// <summary>Player Settings > Optimize Mesh Data (PlayerSettings.stripUnusedMeshComponents).</summary>
        public bool StripUnusedMeshComponents;
    }

    /// <summary>What the build guard needs to know of one baked mesh.</summary>
    public readonly struct BakedMeshRecord
    {
        /// <summary>The asset that names it in messages (the data asset).</summary>
        public readonly string AssetPath;

        /// <summary>Vertices of one copy: the ids are 0 .. VertexCount - 1.</summary>
        public readonly int VertexCount;

        public readonly int Copies;

        /// <summary>Unity uv channel of the ids (2: uv3).</summary>
        public readonly int IdUvChannel;

        public BakedMeshRecord(string assetPath, int vertexCount, int copies, int idUvChannel = MeshChannelNames.VertexIdUvChannel)
        {
            AssetPath = assetPath;
            VertexCount = vertexCount;
            Copies = copies;
            IdUvChannel = idUvChannel;
        }
    }

    /// <summary>
    /// Fails a build whose player settings would corrupt the vertex ids: vertex compression stores a
    /// compressed uv channel as half floats (exact integers only up to 2048), and Optimize Mesh Data
    /// strips uv channels the build's materials do not read, so it can drop the ids.
    /// </summary>
    public static class BuildGuard
    {
        /// <summary>Largest integer range half floats hold exactly: 0 .. 2048.</summary>
        public const int HalfExactIntegers = 2048;

        /// <summary>VertexChannelCompressionFlags.TexCoord0; TexCoord1..3 follow. Channels 4..7 are never compressed.</summary>
        public const int TexCoord0Flag = 1 << 4;

        /// <summary>One message per problem (empty when the build may go on), each naming the asset and the fix.</summary>
        public static List<string> Problems(PlayerMeshSettings settings, IList<BakedMeshRecord> meshes)
        {
            var problems = new List<string>();
            foreach (var mesh in meshes)
            {
                var uv = "uv" + (mesh.IdUvChannel == 0 ? "" : (mesh.IdUvChannel + 1).ToString());
                var flag = "TexCoord" + mesh.IdUvChannel;
                var largest = System.Math.Max(mesh.VertexCount - 1, mesh.Copies - 1);
                if (largest > HalfExactIntegers && Compresses(settings.VertexCompressionMask, mesh.IdUvChannel))
                    problems.Add($"{mesh.AssetPath}: Vertex Compression includes {flag}, which stores {uv} as half floats, exact only up to " +
                                 $"{HalfExactIntegers}, but this mesh has vertex ids up to {largest}. Untick {flag} in " +
                                 "Project Settings > Player > Other Settings > Vertex Compression");
                if (settings.StripUnusedMeshComponents)
                    problems.Add($"{mesh.AssetPath}: Optimize Mesh Data strips mesh channels the build's materials do not read, " +
                                 $"and can drop {uv}, which holds the vertex ids (for example when a material or shader is swapped at runtime). " +
                                 "Untick Project Settings > Player > Other Settings > Optimize Mesh Data");
            }
            return problems;
        }

        static bool Compresses(int? mask, int uvChannel)
        {
            if (!mask.HasValue || uvChannel < 0 || uvChannel > 3) return false;
            return (mask.Value & (TexCoord0Flag << uvChannel)) != 0;
        }

        /// <summary>Most objects a static-batching message names.</summary>
        public const int MaxListed = 5;

        /// <summary>
        /// The message that fails a build of <paramref name="scenePath"/> whose renderers drawn with a GPU
        /// animation material are Batching Static, or null when none is. Static batching combines
        /// meshes in world space, so the shader's object-space positions from the map would be drawn
        /// at the combined mesh's identity transform: the objects would stand at the world origin.
        /// The shaders' DisableBatching tag stops dynamic batching only.
        /// </summary>
        public static string StaticBatchingProblem(string scenePath, IList<string> objectPaths)
        {
            if (objectPaths == null || objectPaths.Count == 0) return null;
            var listed = new List<string>();
            for (var i = 0; i < objectPaths.Count && i < MaxListed; i++) listed.Add(objectPaths[i]);
            var more = objectPaths.Count > MaxListed ? $" and {objectPaths.Count - MaxListed} more" : "";
            return $"{scenePath}: {objectPaths.Count} renderer(s) drawn with a GPU Anim Baker material are Batching Static " +
                   $"({string.Join(", ", listed.ToArray())}{more}). Static batching moves a mesh into world space, and the " +
                   "shader would then draw the animation at the world origin; untick Static > Batching Static on them (GPU " +
                   "instancing batches them instead)";
        }
    }
}

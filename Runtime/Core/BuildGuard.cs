using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>Player settings that can corrupt the vertex ids of a baked mesh.</summary>
    internal sealed class PlayerMeshSettings
    {
        /// <summary>Player Settings > Vertex Compression, with Unity's VertexChannelCompressionFlags bits; null when it cannot be read (not checked then).</summary>
        public int? VertexCompressionMask;

        /// <summary>Player Settings > Optimize Mesh Data (PlayerSettings.stripUnusedMeshComponents).</summary>
        public bool StripUnusedMeshComponents;

        /// <summary>
        /// Whether this Unity version documents that Vertex Compression leaves meshes with Read/Write
        /// enabled alone. Unity 6's manual ("Configure vertex compression": "The mesh must have its
        /// Read/Write Enabled property disabled ... If a mesh fails to meet any of these requirements,
        /// then Unity does not apply vertex compression to that mesh") and the 2021.2+ mesh-compression
        /// page say so; 2019.4's Player Settings page does not state the rule, so there (false) the guard
        /// assumes every mesh is compressed. The Editor sets it with UNITY_2021_2_OR_NEWER.
        /// </summary>
        public bool CompressionSkipsReadableMeshes;
    }

    /// <summary>What the build guard needs to know of one baked mesh in the build.</summary>
    internal readonly struct BakedMeshRecord
    {
        /// <summary>The mesh asset, named in messages.</summary>
        public readonly string AssetPath;

        /// <summary>Vertices of one copy: the ids are 0 .. VertexCount - 1.</summary>
        public readonly int VertexCount;

        public readonly int Copies;

        /// <summary>The mesh's saved Read/Write flag (m_IsReadable).</summary>
        public readonly bool Readable;

        /// <summary>
        /// Whether a material in the build drawn with this mesh (its bake's materials, or a build
        /// prefab's renderers that draw it) reads TEXCOORD2: a package shader, or one with _AnimTime.
        /// </summary>
        public readonly bool UsesPackageShader;

        /// <summary>Unity uv channel of the ids (2: uv3).</summary>
        public readonly int IdUvChannel;

        public BakedMeshRecord(string assetPath, int vertexCount, int copies, bool readable, bool usesPackageShader,
            int idUvChannel = MeshChannelNames.VertexIdUvChannel)
        {
            AssetPath = assetPath;
            VertexCount = vertexCount;
            Copies = copies;
            Readable = readable;
            UsesPackageShader = usesPackageShader;
            IdUvChannel = idUvChannel;
        }
    }

    /// <summary>One bake in the project as the guard finds it: its data and mesh assets and the materials drawn with its mesh.</summary>
    internal sealed class BakedAssets
    {
        public string DataPath;
        public string MeshPath;
        public int VertexCount;
        public int Copies = 1;

        /// <summary>The mesh's saved Read/Write flag.</summary>
        public bool MeshReadable;

        /// <summary>Materials drawn with the mesh: the bake's own and those of renderers that draw it.</summary>
        public readonly List<string> MaterialPaths = new List<string>();
    }

    /// <summary>
    /// Fails a build whose player settings would corrupt the vertex ids of a baked mesh the build
    /// contains. Two settings can, and only under these conditions:
    /// <list type="bullet">
    /// <item>Vertex Compression with TexCoord2 (uv3) ticked stores uv3 as half floats, exact only up to
    /// 2048: a risk for a mesh whose ids go past 2048 and that Unity compresses. Unity 6 and the
    /// 2021.2+ manual: only meshes with Read/Write disabled (and not skinned, Mesh Compression Off,
    /// FP16 support, not dynamic-batching eligible) are compressed, so only a non-readable mesh is at
    /// risk. 2019.4's manual does not state the Read/Write rule, so there every such mesh is.</item>
    /// <item>Optimize Mesh Data (PlayerSettings.stripUnusedMeshComponents, same docs from 5.x to 2022.3:
    /// "Mesh components ... that are not in use will be removed ... if a mesh uses a simple Diffuse
    /// shader when building the game, Unity will remove tangent vectors"): per mesh, by the shaders it
    /// is drawn with, so a risk only for a mesh none of whose materials in the build reads TEXCOORD2.
    /// Both package shaders read it (GPUAnimUnlitBuiltin.cginc, GPUAnimUnlitURPInput.hlsl).</item>
    /// </list>
    /// </summary>
    internal static class BuildGuard
    {
        /// <summary>Largest integer range half floats hold exactly: 0 .. 2048.</summary>
        public const int HalfExactIntegers = Readability.HalfExactIntegers;

        /// <summary>VertexChannelCompressionFlags.TexCoord0; TexCoord1..3 follow. Channels 4..7 are never compressed.</summary>
        public const int TexCoord0Flag = 1 << 4;

        /// <summary>
        /// A material whose shader reads TEXCOORD2 for the vertex id: one of the package's shaders, or
        /// any shader with the package's _AnimTime property (a copy or a custom GPU animation shader).
        /// </summary>
        public static bool IsPackageMaterial(string shaderName, bool hasAnimTime) =>
            hasAnimTime || shaderName == ShaderNames.Unlit || shaderName == ShaderNames.UrpUnlit;

        /// <summary>
        /// The build's baked meshes: one record per mesh asset the build contains (directly, or through
        /// its data asset), whose materials count only where the build contains them. Bakes outside
        /// the build are left out.
        /// </summary>
        public static List<BakedMeshRecord> MeshesInBuild(IEnumerable<BakedAssets> project, ICollection<string> buildPaths,
            ICollection<string> packageMaterialPaths)
        {
            var byMesh = new Dictionary<string, BakedAssets>();
            var usesPackage = new Dictionary<string, bool>();
            var order = new List<string>();
            foreach (var baked in project)
            {
                if (baked == null || string.IsNullOrEmpty(baked.MeshPath) || baked.VertexCount <= 0) continue;
                var inBuild = buildPaths.Contains(baked.MeshPath) || (baked.DataPath != null && buildPaths.Contains(baked.DataPath));
                if (!inBuild) continue;
                var package = false;
                foreach (var material in baked.MaterialPaths)
                    if (buildPaths.Contains(material) && packageMaterialPaths.Contains(material)) package = true;
                if (!byMesh.ContainsKey(baked.MeshPath))
                {
                    byMesh[baked.MeshPath] = baked;
                    usesPackage[baked.MeshPath] = false;
                    order.Add(baked.MeshPath);
                }
                usesPackage[baked.MeshPath] |= package;
            }
            var records = new List<BakedMeshRecord>();
            foreach (var path in order)
            {
                var baked = byMesh[path];
                records.Add(new BakedMeshRecord(path, baked.VertexCount, baked.Copies, baked.MeshReadable, usesPackage[path]));
            }
            return records;
        }

        /// <summary>One message per problem (empty when the build may go on), each naming the asset, the setting and the fix.</summary>
        public static List<string> Problems(PlayerMeshSettings settings, IList<BakedMeshRecord> meshes)
        {
            var problems = new List<string>();
            foreach (var mesh in meshes)
            {
                var uv = "uv" + (mesh.IdUvChannel == 0 ? "" : (mesh.IdUvChannel + 1).ToString());
                var flag = "TexCoord" + mesh.IdUvChannel;
                var largest = Readability.LargestId(mesh.VertexCount, mesh.Copies);
                var compressed = Compresses(settings.VertexCompressionMask, mesh.IdUvChannel) &&
                                 (!mesh.Readable || !settings.CompressionSkipsReadableMeshes);
                if (largest > HalfExactIntegers && compressed)
                {
                    var why = settings.CompressionSkipsReadableMeshes
                        ? "this mesh is saved with Read/Write disabled, so Unity compresses it"
                        : "this Unity version's manual does not say that Read/Write meshes are left uncompressed, so the guard assumes this one is compressed";
                    var fix = settings.CompressionSkipsReadableMeshes
                        ? $"Re-bake it (a bake saves a mesh whose ids pass {HalfExactIntegers} with Read/Write on, which Unity does not compress), " +
                          $"or untick {flag} in Project Settings > Player > Other Settings > Vertex Compression"
                        : $"Untick {flag} in Project Settings > Player > Other Settings > Vertex Compression";
                    problems.Add($"{mesh.AssetPath}: Vertex Compression includes {flag}, which stores {uv} as half floats, exact only up to " +
                                 $"{HalfExactIntegers}, and this mesh has vertex ids up to {largest}; {why}. {fix}");
                }
                if (settings.StripUnusedMeshComponents && !mesh.UsesPackageShader)
                    problems.Add($"{mesh.AssetPath}: Optimize Mesh Data strips mesh data the materials drawn with a mesh do not read, and no " +
                                 $"material drawn with this mesh in the build uses a GPU Anim Baker shader ({ShaderNames.Unlit}, {ShaderNames.UrpUnlit} " +
                                 $"or one with {ShaderPropertyNames.AnimTime}), so {uv}, which holds the vertex ids, can be stripped. Draw it with " +
                                 "its baked materials (or another GPU Anim Baker material), or untick Project Settings > Player > Other Settings > " +
                                 "Optimize Mesh Data");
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

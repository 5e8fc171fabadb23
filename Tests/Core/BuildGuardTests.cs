using System.Collections.Generic;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class BuildGuardTests
    {
        // VertexChannelCompressionFlags: Normal 2, Tangent 4, Color 8, TexCoord0 16, TexCoord1 32, TexCoord2 64, TexCoord3 128.
        const int TexCoord2 = 64;
        const int EverythingButTexCoord2 = 2 | 4 | 8 | 16 | 32 | 128;

        // Unity's default: Normal, Tangent, TexCoord0, TexCoord2, TexCoord3 (Unity 6 "Configure vertex compression").
        const int UnityDefault = 2 | 4 | 16 | 64 | 128;

        const string FoxMesh = "Assets/Fox/Fox_AnimMesh.asset";
        const string FoxData = "Assets/Fox/Fox_AnimData.asset";
        const string FoxMaterial = "Assets/Fox/Fox_GPUAnim.mat";

        static BakedMeshRecord Record(int vertices, int copies, bool readable, bool package = true, int channel = MeshChannelNames.VertexIdUvChannel) =>
            new BakedMeshRecord(FoxMesh, vertices, copies, readable, package, channel);

        // Unity 6 (and 2021.2+): Vertex Compression skips Read/Write meshes. 2019.4: assumed not to.
        static PlayerMeshSettings Unity6(int? mask, bool strip = false) =>
            new PlayerMeshSettings { VertexCompressionMask = mask, StripUnusedMeshComponents = strip, CompressionSkipsReadableMeshes = true };

        static PlayerMeshSettings Unity2019(int? mask, bool strip = false) =>
            new PlayerMeshSettings { VertexCompressionMask = mask, StripUnusedMeshComponents = strip, CompressionSkipsReadableMeshes = false };

        /// <summary>A default bake: the readability decision makes the mesh readable once its ids pass 2048.</summary>
        static BakedAssets Bake(int vertices, int copies = 1, string mesh = FoxMesh, string data = FoxData, string material = FoxMaterial)
        {
            var bake = new BakedAssets
            {
                DataPath = data, MeshPath = mesh, VertexCount = vertices, Copies = copies,
                MeshReadable = Readability.MeshReadable(false, vertices, copies)
            };
            bake.MaterialPaths.Add(material);
            return bake;
        }

        static List<BakedMeshRecord> InBuild(IEnumerable<BakedAssets> project, string[] build, params string[] packageMaterials) =>
            BuildGuard.MeshesInBuild(project, new HashSet<string>(build), new HashSet<string>(packageMaterials));

        // --- Vertex compression -------------------------------------------------------------------

        [Test]
        public void Problems_DefaultSettingsLargeDefaultBake_Passes()
        {
            // 5000 vertices: ids up to 4999. The bake saved the mesh readable, and Unity leaves Read/Write meshes uncompressed.
            var meshes = InBuild(new[] { Bake(5000) }, new[] { FoxData, FoxMesh, FoxMaterial }, FoxMaterial);
            Assert.AreEqual(1, meshes.Count);
            Assert.IsTrue(meshes[0].Readable);
            Assert.AreEqual(0, BuildGuard.Problems(Unity6(UnityDefault, strip: true), meshes).Count);
        }

        [Test]
        public void Problems_NonReadableLargeMeshWithTexCoord2Compression_FailsNamingTheAssetAndTheFix()
        {
            var problems = BuildGuard.Problems(Unity6(UnityDefault), new[] { Record(5000, 1, readable: false) });
            Assert.AreEqual(1, problems.Count);
            StringAssert.StartsWith(FoxMesh + ": Vertex Compression includes TexCoord2", problems[0]);
            StringAssert.Contains("vertex ids up to 4999", problems[0]);
            StringAssert.Contains("Read/Write disabled", problems[0]);
            StringAssert.Contains("Re-bake it", problems[0]);
            StringAssert.Contains("untick TexCoord2 in Project Settings > Player > Other Settings > Vertex Compression", problems[0]);
        }

        [Test]
        public void Problems_Unity2019_AssumesEveryMeshCompressed_FailsEvenReadable()
        {
            var problems = BuildGuard.Problems(Unity2019(UnityDefault), new[] { Record(5000, 1, readable: true) });
            Assert.AreEqual(1, problems.Count);
            StringAssert.StartsWith(FoxMesh + ": Vertex Compression includes TexCoord2", problems[0]);
            StringAssert.Contains("does not say that Read/Write meshes are left uncompressed", problems[0]);
            StringAssert.Contains("Untick TexCoord2 in Project Settings > Player > Other Settings > Vertex Compression", problems[0]);
            Assert.AreEqual(0, BuildGuard.Problems(Unity2019(EverythingButTexCoord2), new[] { Record(5000, 1, readable: true) }).Count);
        }

        [Test]
        public void Problems_CompressedUv3WithIdsUpTo2048_Passes()
        {
            // Ids 0..2048 are exact in half floats, so they survive compression even on a non-readable mesh.
            Assert.AreEqual(0, BuildGuard.Problems(Unity6(TexCoord2), new[] { Record(2049, 3, readable: false) }).Count);
            Assert.AreEqual(0, BuildGuard.Problems(Unity2019(TexCoord2), new[] { Record(2049, 3, readable: false) }).Count);
        }

        [Test]
        public void Problems_CopyIndexBeyond2048_Fails()
        {
            Assert.AreEqual(1, BuildGuard.Problems(Unity6(TexCoord2), new[] { Record(10, 2050, readable: false) }).Count);
        }

        [Test]
        public void Problems_OtherChannelsCompressed_Passes()
        {
            Assert.AreEqual(0, BuildGuard.Problems(Unity6(EverythingButTexCoord2), new[] { Record(5000, 1, readable: false) }).Count);
        }

        [Test]
        public void Problems_IdsInAChannelCompressionNeverTouches_Passes()
        {
            Assert.AreEqual(0, BuildGuard.Problems(Unity6(-1), new[] { Record(5000, 1, readable: false, channel: 4) }).Count);
        }

        [Test]
        public void Problems_UnreadableMask_NotChecked()
        {
            Assert.AreEqual(0, BuildGuard.Problems(Unity6(null), new[] { Record(5000, 1, readable: false) }).Count);
        }

        // --- Optimize Mesh Data -------------------------------------------------------------------

        [Test]
        public void Problems_OptimizeMeshDataWithPackageShadersInTheBuild_Passes()
        {
            var meshes = InBuild(new[] { Bake(300) }, new[] { FoxData, FoxMesh, FoxMaterial }, FoxMaterial);
            Assert.IsTrue(meshes[0].UsesPackageShader);
            Assert.AreEqual(0, BuildGuard.Problems(Unity6(0, strip: true), meshes).Count);
        }

        [Test]
        public void Problems_OptimizeMeshDataWithoutAPackageMaterial_FailsNamingTheAsset()
        {
            // The baked mesh is in the build through a prefab drawn with a material whose shader does not read TEXCOORD2.
            var bake = Bake(300);
            bake.MaterialPaths.Add("Assets/Fox/Plain.mat");
            var meshes = InBuild(new[] { bake }, new[] { FoxMesh, "Assets/Fox/Plain.mat", "Assets/Fox/Fox.prefab" });
            Assert.AreEqual(1, meshes.Count);
            Assert.IsFalse(meshes[0].UsesPackageShader);
            var problems = BuildGuard.Problems(Unity6(0, strip: true), meshes);
            Assert.AreEqual(1, problems.Count);
            StringAssert.StartsWith(FoxMesh + ": Optimize Mesh Data", problems[0]);
            StringAssert.Contains("uv3", problems[0]);
            StringAssert.Contains(ShaderNames.Unlit, problems[0]);
            StringAssert.Contains("untick Project Settings > Player > Other Settings > Optimize Mesh Data", problems[0]);
        }

        [Test]
        public void Problems_OptimizeMeshDataOff_IgnoresMaterials()
        {
            Assert.AreEqual(0, BuildGuard.Problems(Unity6(0), new[] { Record(300, 1, readable: false, package: false) }).Count);
        }

        [Test]
        public void IsPackageMaterial_PackageShadersOrAnimTime()
        {
            Assert.IsTrue(BuildGuard.IsPackageMaterial("GPUAnimBaker/Unlit", false));
            Assert.IsTrue(BuildGuard.IsPackageMaterial("GPUAnimBaker/URP/Unlit", false));
            Assert.IsTrue(BuildGuard.IsPackageMaterial("Custom/MyCrowd", true));
            Assert.IsFalse(BuildGuard.IsPackageMaterial("Universal Render Pipeline/Lit", false));
            Assert.IsFalse(BuildGuard.IsPackageMaterial("", false));
        }

        // --- What the build contains --------------------------------------------------------------

        [Test]
        public void MeshesInBuild_UnusedBakeOutsideTheBuild_NoRecordAndNoRefusal()
        {
            var unused = Bake(5000, mesh: "Assets/Old/Old_AnimMesh.asset", data: "Assets/Old/Old_AnimData.asset", material: "Assets/Old/Old.mat");
            unused.MeshReadable = false;
            var meshes = InBuild(new[] { unused }, new[] { "Assets/Scenes/Main.unity", "Assets/Resources/Ui.prefab" });
            Assert.AreEqual(0, meshes.Count);
            Assert.AreEqual(0, BuildGuard.Problems(Unity2019(-1, strip: true), meshes).Count);
        }

        [Test]
        public void MeshesInBuild_PackageMaterialOutsideTheBuild_DoesNotCount()
        {
            var meshes = InBuild(new[] { Bake(300) }, new[] { FoxMesh }, FoxMaterial);
            Assert.AreEqual(1, meshes.Count);
            Assert.IsFalse(meshes[0].UsesPackageShader);
        }

        [Test]
        public void MeshesInBuild_OneRecordPerMesh_AnyBakeMaterialCounts()
        {
            var first = Bake(300, material: "Assets/Fox/Plain.mat");
            var second = Bake(300, data: "Assets/Fox/Fox_AnimData 1.asset");
            var meshes = InBuild(new[] { first, second }, new[] { FoxMesh, FoxMaterial, "Assets/Fox/Plain.mat" }, FoxMaterial);
            Assert.AreEqual(1, meshes.Count);
            Assert.IsTrue(meshes[0].UsesPackageShader);
            Assert.AreEqual(300, meshes[0].VertexCount);
        }

        [TestCase("Assets/Resources/Fox_AnimData.asset", true)]
        [TestCase("Assets/Art/resources/Fox.prefab", true)]
        [TestCase("Packages/com.example.crowd/Resources/Crowd.prefab", true)]
        [TestCase("Assets/Resources/Editor/Tool.asset", true)]
        [TestCase("Assets/Editor/Resources/Icon.png", false)]
        [TestCase("Assets/Resources", false)]
        [TestCase("Assets/Art/Fox.prefab", false)]
        [TestCase("*/Resources/", false)]
        [TestCase("Scenes In Build", false)]
        [TestCase("", false)]
        public void IsInResourcesFolder(string path, bool expected) => Assert.AreEqual(expected, BuildContent.IsInResourcesFolder(path));

        // --- Readability --------------------------------------------------------------------------

        [TestCase(false, 2049, 1, false)]
        [TestCase(false, 2049, 2049, false)]
        [TestCase(false, 2050, 1, true)]
        [TestCase(false, 10, 2050, true)]
        [TestCase(true, 3, 1, true)]
        public void MeshReadable_KeepReadableOrIdsBeyondHalfFloats(bool keep, int vertices, int copies, bool expected) =>
            Assert.AreEqual(expected, Readability.MeshReadable(keep, vertices, copies));

        [Test]
        public void MapsReadable_FollowTheOptionOnly()
        {
            Assert.IsFalse(Readability.MapsReadable(false));
            Assert.IsTrue(Readability.MapsReadable(true));
        }

        [Test]
        public void Describe_SaysWhatIsReadableAndWhy()
        {
            Assert.AreEqual("Readable in players: no (ids fit half floats)", Readability.Describe(false, 2049, 1));
            StringAssert.StartsWith("Readable in players: maps no, mesh yes (ids up to 4999 exceed half floats", Readability.Describe(false, 5000, 1));
            StringAssert.StartsWith("Readable in players: yes, maps and mesh", Readability.Describe(true, 3, 1));
        }

        [TestCase(1728, false, "Readable in players: no (ids fit half floats)")]
        [TestCase(5000, false, "Readable in players: maps no, mesh yes (ids up to 4999 exceed half floats")]
        [TestCase(1728, true, "Readable in players: yes, maps and mesh")]
        public void BakePlan_SaysWhatIsReadableInPlayers(int vertices, bool keep, string line)
        {
            var request = new BakeRequest();
            request.Model.AssetPath = "Assets/Fox.fbx";
            request.Model.SkinnedRenderers = 1;
            request.Model.VertexCount = vertices;
            request.Model.IndexCount = 1000;
            request.Model.HasAnimation = true;
            request.Model.Materials.Add("Fox_Material");
            request.Model.Clips.Add(new ClipChoice { Name = "Run", Length = 1f, FrameRate = 30f, Loop = true });
            request.Mesh.KeepReadable = keep;
            StringAssert.Contains("\n" + line, BakePlanSummary.Describe(request, request.Plan()).Replace("\r", ""));
        }

        [Test]
        public void HalfExactIntegers_MatchesHalfFloatPrecision()
        {
            Assert.AreEqual(2048f, HalfFloat.ToFloat(HalfFloat.FromFloat(BuildGuard.HalfExactIntegers)));
            Assert.AreNotEqual(2049f, HalfFloat.ToFloat(HalfFloat.FromFloat(BuildGuard.HalfExactIntegers + 1)));
            for (var id = 0; id <= Readability.HalfExactIntegers; id++)
                Assert.AreEqual((float)id, HalfFloat.ToFloat(HalfFloat.FromFloat(id)));
        }

        [Test]
        public void StaticBatchingProblem_NamesTheSceneAndTheObjects()
        {
            Assert.IsNull(BuildGuard.StaticBatchingProblem("Assets/Crowd.unity", new string[0]));
            var objects = new[] { "Crowd/Soldier 1", "Crowd/Soldier 2", "a", "b", "c", "d", "e" };
            var message = BuildGuard.StaticBatchingProblem("Assets/Crowd.unity", objects);
            StringAssert.StartsWith("Assets/Crowd.unity: 7 renderer(s) drawn with a GPU Anim Baker material are Batching Static (Crowd/Soldier 1, Crowd/Soldier 2, a, b, c and 2 more)", message);
            StringAssert.Contains("untick Static > Batching Static", message);
        }
    }
}

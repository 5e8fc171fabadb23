using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class OutputNamesTests
    {
        static LayoutPlan Layout(Precision precision, Layout layout) =>
            LayoutPlan.Create("Fox", precision, layout, 10, 2048, LayoutPlan.DefaultMaxHeight, new[] { "Run", "Walk" }, new[] { 4, 8 });

        [Test]
        public void Folder_NextToTheSourceNamedAfterIt()
        {
            Assert.AreEqual("Assets/Models/Fox", OutputNames.Folder("Assets/Models/Fox.fbx"));
            Assert.AreEqual("Assets/Fox_v2", OutputNames.Folder("Assets/Fox v2.prefab"));
            Assert.AreEqual("Assets/Models/Fox", OutputNames.Folder("Assets\\Models\\Fox.fbx"));
        }

        [TestCase("Packages/com.studio.art/Fox.fbx")]
        [TestCase("Fox.fbx")]
        public void Folder_OutsideAssets_ThrowsSayingToCopyIt(string path)
        {
            var e = Assert.Throws<BakeException>(() => OutputNames.Folder(path));
            Assert.AreEqual(path, e.Subject);
            StringAssert.Contains("read-only", e.Message);
            StringAssert.Contains("Copy the model into Assets/", e.Message);
        }

        [Test]
        public void All_NamesCarryPurposeAndSettings()
        {
            var assets = OutputNames.All("Assets/Models/Fox.fbx", Layout(Precision.Rgb24x2, GPUAnimBaker.Layout.PerClip), 3, new[] { "Body", "Eyes" });
            var paths = assets.ConvertAll(a => a.Path);
            Assert.AreEqual(new[]
            {
                "Assets/Models/Fox/Fox_Run_AnimMap_RGB24x2_Hi.asset",
                "Assets/Models/Fox/Fox_Run_AnimMap_RGB24x2_Lo.asset",
                "Assets/Models/Fox/Fox_Walk_AnimMap_RGB24x2_Hi.asset",
                "Assets/Models/Fox/Fox_Walk_AnimMap_RGB24x2_Lo.asset",
                "Assets/Models/Fox/Fox_AnimMesh_3Copies.asset",
                "Assets/Models/Fox/Fox_Body_AnimMat.mat",
                "Assets/Models/Fox/Fox_Eyes_AnimMat.mat",
                "Assets/Models/Fox/Fox_AnimData.asset",
                "Assets/Models/Fox/Fox_GPUAnim.prefab"
            }, paths.ToArray());
            Assert.AreEqual(OutputKind.Map, assets[3].Kind);
            Assert.AreEqual(1, assets[3].Index);
            Assert.AreEqual(1, assets[3].File);
            Assert.AreEqual(OutputKind.Material, assets[6].Kind);
            Assert.AreEqual(1, assets[6].Index);
        }

        [Test]
        public void All_AtlasOneCopy_OneMapAndAPlainMeshName()
        {
            var assets = OutputNames.All("Assets/Fox.fbx", Layout(Precision.Half, GPUAnimBaker.Layout.Atlas), 1, new[] { "Body" });
            Assert.AreEqual("Assets/Fox/Fox_Atlas_AnimMap_RGBAHalf.asset", assets[0].Path);
            Assert.AreEqual("Assets/Fox/Fox_AnimMesh.asset", assets[1].Path);
        }

        [Test]
        public void All_PrefabDataAndMaterialNamesDoNotChangeWithSettings()
        {
            var a = OutputNames.All("Assets/Fox.fbx", Layout(Precision.Rgb24, GPUAnimBaker.Layout.Atlas), 1, new[] { "Body" });
            var b = OutputNames.All("Assets/Fox.fbx", Layout(Precision.Half, GPUAnimBaker.Layout.PerClip), 4, new[] { "Body" });
            Assert.AreEqual(a[a.Count - 1].Path, b[b.Count - 1].Path);
            Assert.AreEqual(a[a.Count - 2].Path, b[b.Count - 2].Path);
            Assert.AreEqual(a[a.Count - 3].Path, b[b.Count - 3].Path);
        }

        [Test]
        public void UniqueNames_NumbersCollisionsAndNamesEmptySlots()
        {
            Assert.AreEqual(new[] { "Body", "body_2", "Default", "Body_3", "Fur_Coat" },
                OutputNames.UniqueNames(new[] { "Body", "body", null, "Body", "Fur Coat" }).ToArray());
        }

        [Test]
        public void IsOutsideAssets_FolderBoundary()
        {
            var root = System.IO.Path.Combine(System.IO.Path.GetTempPath(), "Project");
            Assert.IsFalse(OutputNames.IsOutsideAssets(root, System.IO.Path.Combine(root, "Assets")));
            Assert.IsFalse(OutputNames.IsOutsideAssets(root, System.IO.Path.Combine(root, "Assets/Bundles/Fox")));
            Assert.IsTrue(OutputNames.IsOutsideAssets(root, System.IO.Path.Combine(root, "AssetsExport/Fox")));
            Assert.IsTrue(OutputNames.IsOutsideAssets(root, System.IO.Path.Combine(root, "GPUAnimBundles/Fox")));
        }

        [Test]
        public void ModelName_IsTheFileNameMadeSafe()
        {
            Assert.AreEqual("Fox", OutputNames.ModelName("Assets/Models/Fox.fbx"));
            Assert.AreEqual("Fox__1_", OutputNames.ModelName("Assets/Fox (1).prefab"));
        }
    }
}

using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class ImportScopeTests
    {
        const string FoxGuid = "0123456789abcdef0123456789abcdef";

        [Test]
        public void Covers_NothingListed_TouchesNothing()
        {
            Assert.IsFalse(new ImportScope().Covers("Assets/Models/Fox.fbx", FoxGuid));
        }

        [Test]
        public void Covers_ModelsBelowAListedFolder()
        {
            var scope = new ImportScope();
            scope.AddFolder("Assets/Baked/");
            Assert.IsTrue(scope.Covers("Assets/Baked/Fox.fbx", ""));
            Assert.IsTrue(scope.Covers("Assets/Baked/Deep/Er/Fox.fbx", ""));
            Assert.IsTrue(scope.Covers("assets/baked/Fox.fbx", ""), "Unity paths compare ignoring case on Windows and macOS");
        }

        [Test]
        public void Covers_FolderNameMustMatchWhole()
        {
            var scope = new ImportScope();
            scope.AddFolder("Assets/Baked");
            Assert.IsFalse(scope.Covers("Assets/BakedOld/Fox.fbx", ""));
            Assert.IsFalse(scope.Covers("Assets/Baked.fbx", ""));
            Assert.IsFalse(scope.Covers("Assets/Other/Fox.fbx", ""));
        }

        [Test]
        public void Covers_AssetsFolder_CoversEveryModel()
        {
            var scope = new ImportScope();
            scope.AddFolder("Assets");
            Assert.IsTrue(scope.Covers("Assets/Fox.fbx", ""));
        }

        [Test]
        public void Covers_MarkedModelByGuid_WhereverItMoves()
        {
            var scope = new ImportScope();
            Assert.IsTrue(scope.Mark(FoxGuid));
            Assert.IsFalse(scope.Mark(FoxGuid));
            Assert.IsTrue(scope.Covers("Assets/Anywhere/Renamed.fbx", FoxGuid));
            Assert.IsFalse(scope.Covers("Assets/Anywhere/Other.fbx", "fedcba9876543210fedcba9876543210"));
            Assert.IsTrue(scope.Unmark(FoxGuid));
            Assert.IsFalse(scope.Covers("Assets/Anywhere/Renamed.fbx", FoxGuid));
        }

        [Test]
        public void AddFolder_OnceAndOnlyInAssets()
        {
            var scope = new ImportScope();
            Assert.IsTrue(scope.AddFolder("Assets/Baked"));
            Assert.IsFalse(scope.AddFolder("Assets/baked/"));
            Assert.AreEqual(1, scope.Folders.Count);
            var e = Assert.Throws<BakeException>(() => scope.AddFolder("Packages/com.x/Models"));
            StringAssert.Contains("read-only", e.Message);
            Assert.IsTrue(scope.RemoveFolder("Assets/Baked/"));
            Assert.AreEqual(0, scope.Folders.Count);
        }

        [Test]
        public void Changes_GenericCompressedModel_BecomesLegacyUncompressed()
        {
            var changes = ImportRules.Changes(new ModelImportState
            {
                ImportAnimation = false, AnimationType = "Generic", AnimationCompression = "Optimal", OptimizeGameObjects = true
            });
            Assert.AreEqual(4, changes.Count);
            Assert.AreEqual(ImportSetting.AnimationType, changes[1].Setting);
            Assert.AreEqual("Generic", changes[1].From);
            Assert.AreEqual("Legacy", changes[1].To);
            Assert.AreEqual("GPU Anim Baker import rule: Assets/Fox.fbx: Anim. Compression Optimal -> Off",
                ImportRules.Describe("Assets/Fox.fbx", changes[2]));
        }

        [Test]
        public void Changes_CompliantModel_NoChange()
        {
            var changes = ImportRules.Changes(new ModelImportState
            {
                ImportAnimation = true, AnimationType = "Legacy", AnimationCompression = "Off", OptimizeGameObjects = false
            });
            Assert.AreEqual(0, changes.Count);
        }
    }
}

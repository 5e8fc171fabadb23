using System.Collections.Generic;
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

        static readonly string[] Models =
        {
            "Assets/Baked/Fox.fbx", "Assets/Baked/Deep/Wolf.fbx", "Assets/BakedOld/Fox.fbx", "Assets/Other/Bird.fbx",
            "Assets/Root.fbx", "assets/baked/Cat.fbx"
        };

        static string GuidOf(string path) => "guid-" + path.ToLowerInvariant();

        /// <summary>
        /// What Unity records for a model at import: the value of each custom dependency it declared
        /// (null for a name nobody registered). A model re-imports when that record differs from now.
        /// </summary>
        static string Record(ImportScope scope, string path)
        {
            var registered = new HashSet<string>(ImportRuleDependency.Registered(scope));
            var values = ImportRuleDependency.NamesOf(path, GuidOf(path))
                .ConvertAll(n => n + "=" + (registered.Contains(n) ? ImportRuleDependency.RuledValue : "null"));
            return string.Join(";", values.ToArray());
        }

        static List<string> Reimported(ImportScope before, ImportScope after)
        {
            var models = new List<string>();
            foreach (var model in Models)
                if (Record(before, model) != Record(after, model)) models.Add(model);
            return models;
        }

        static ImportScope Scope(string[] folders, params string[] marked)
        {
            var scope = new ImportScope();
            foreach (var folder in folders) scope.AddFolder(folder);
            foreach (var path in marked) scope.Mark(GuidOf(path));
            return scope;
        }

        [Test]
        public void Dependency_ARegisteredNameOfTheModelIsExactlyItsCoverage()
        {
            var scopes = new[]
            {
                Scope(new string[0]), Scope(new[] { "Assets/Baked" }), Scope(new[] { "Assets/BAKED/" }),
                Scope(new[] { "Assets" }), Scope(new[] { "Assets/Baked/Deep" }, "Assets/Other/Bird.fbx"),
                Scope(new string[0], "Assets/Root.fbx")
            };
            foreach (var scope in scopes)
            {
                var registered = new HashSet<string>(ImportRuleDependency.Registered(scope));
                foreach (var model in Models)
                    Assert.AreEqual(scope.Covers(model, GuidOf(model)),
                        ImportRuleDependency.NamesOf(model, GuidOf(model)).Exists(registered.Contains),
                        $"{model} in scope [{string.Join(", ", scope.Folders.ToArray())}] + {scope.MarkedModels.Count} mark(s)");
            }
        }

        [Test]
        public void Dependency_InstallingWithNoScopeReimportsNoModel()
        {
            // Before the package: nothing registered. After: the empty scope registers nothing.
            Assert.AreEqual(0, ImportRuleDependency.Registered(new ImportScope()).Count);
            CollectionAssert.IsEmpty(Reimported(new ImportScope(), new ImportScope()));
        }

        [Test]
        public void Dependency_AddingOrRemovingAFolderReimportsOnlyTheModelsBelowIt()
        {
            var before = Scope(new[] { "Assets/Other" });
            var after = Scope(new[] { "Assets/Other", "Assets/Baked" });
            var below = new List<string> { "Assets/Baked/Fox.fbx", "Assets/Baked/Deep/Wolf.fbx", "assets/baked/Cat.fbx" };
            CollectionAssert.AreEqual(below, Reimported(before, after));
            CollectionAssert.AreEqual(below, Reimported(after, before), "removing the folder reverts exactly its models");
        }

        [Test]
        public void Dependency_MarkingAModelReimportsOnlyIt()
        {
            CollectionAssert.AreEqual(new List<string> { "Assets/Root.fbx" },
                Reimported(Scope(new[] { "Assets/Baked" }), Scope(new[] { "Assets/Baked" }, "Assets/Root.fbx")));
        }

        [Test]
        public void Changes_AreTheEntriesAddedOrRemoved()
        {
            var before = Scope(new[] { "Assets/Other", "Assets/Baked" }, "Assets/Root.fbx");
            var after = Scope(new[] { "Assets/BAKED/", "Assets/New" }, "Assets/Other/Bird.fbx");
            var changes = ImportRuleDependency.Changes(before, after);
            CollectionAssert.AreEquivalent(new[] { "Assets/New", "Assets/Other" }, changes.Folders, "a folder in both, in another case, is no change");
            CollectionAssert.AreEquivalent(new[] { GuidOf("Assets/Other/Bird.fbx"), GuidOf("Assets/Root.fbx") }, changes.MarkedModels);
            var same = ImportRuleDependency.Changes(after, after);
            Assert.AreEqual(0, same.Folders.Count + same.MarkedModels.Count);
        }

        [Test]
        public void Changes_NeverAppliedHereMakesEveryEntryAChange()
        {
            var scope = Scope(new[] { "Assets/Baked" }, "Assets/Root.fbx");
            var changes = ImportRuleDependency.Changes(null, scope);
            CollectionAssert.AreEqual(scope.Folders, changes.Folders);
            CollectionAssert.AreEqual(scope.MarkedModels, changes.MarkedModels);
            // A model the changes cover is exactly one whose coverage may have changed.
            foreach (var model in Models)
                Assert.AreEqual(scope.Covers(model, GuidOf(model)), changes.Covers(model, GuidOf(model)), model);
        }

        [Test]
        public void Dependency_ValueCarriesTheRulesVersion()
        {
            StringAssert.Contains(ImportRuleDependency.RulesVersion.ToString(), ImportRuleDependency.RuledValue);
            StringAssert.StartsWith(ImportRuleDependency.Prefix, ImportRuleDependency.FolderName("Assets/X"));
            Assert.AreEqual(ImportRuleDependency.FolderName("Assets/Baked/"), ImportRuleDependency.FolderName("assets\\BAKED"));
        }
    }
}

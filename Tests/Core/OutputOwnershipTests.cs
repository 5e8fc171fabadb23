using System.Collections.Generic;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class OutputOwnershipTests
    {
        const string Source = "Assets/Fox.fbx";
        const string SourceGuid = "f0f0f0f0f0f0f0f0f0f0f0f0f0f0f0f0";
        const string Data = "Assets/Fox/Fox_AnimData.asset";
        const string Mesh = "Assets/Fox/Fox_AnimMesh.asset";
        const string Prefab = "Assets/Fox/Fox_GPUAnim.prefab";

        static readonly List<OutputAsset> Targets = new List<OutputAsset>
        {
            new OutputAsset(OutputKind.Mesh, Mesh),
            new OutputAsset(OutputKind.Data, Data),
            new OutputAsset(OutputKind.Prefab, Prefab)
        };

        /// <summary>The ledger an earlier bake of Source wrote, with GUIDs "g-" + path.</summary>
        static BakeLedger EarlierBake(params string[] paths)
        {
            var ledger = new BakeLedger { SourcePath = Source, SourceGuid = SourceGuid };
            foreach (var path in paths) ledger.Add(path, "g-" + path);
            return ledger;
        }

        static OwnershipPlan Check(BakeLedger ledger, Dictionary<string, string> files, IList<OutputAsset> targets = null) =>
            OutputOwnership.Check(Source, SourceGuid, targets ?? Targets, Data, ledger, p => files.TryGetValue(p, out var g) ? g : null);

        [Test]
        public void Check_FirstBake_CreatesEverything()
        {
            var plan = Check(null, new Dictionary<string, string>());
            Assert.AreEqual(OutputAction.Create, plan.Actions[Mesh]);
            Assert.AreEqual(OutputAction.Create, plan.Actions[Prefab]);
            Assert.AreEqual(0, plan.Stale.Count);
        }

        [Test]
        public void Check_Rebake_UpdatesItsOwnAssetsInPlace()
        {
            var files = new Dictionary<string, string> { { Mesh, "g-" + Mesh }, { Data, "g-" + Data }, { Prefab, "g-" + Prefab } };
            var plan = Check(EarlierBake(Mesh, Data, Prefab), files);
            Assert.AreEqual(OutputAction.Update, plan.Actions[Mesh]);
            Assert.AreEqual(OutputAction.Update, plan.Actions[Data]);
            Assert.AreEqual(OutputAction.Update, plan.Actions[Prefab]);
        }

        [Test]
        public void Check_UsersFileAtATargetPath_RefusedNamingIt()
        {
            var files = new Dictionary<string, string> { { Prefab, "users-own-guid" } };
            var e = Assert.Throws<BakeException>(() => Check(null, files));
            Assert.AreEqual(Prefab, e.Subject);
            StringAssert.Contains("was not made by a bake of 'Assets/Fox.fbx'", e.Message);
            StringAssert.Contains("left untouched", e.Message);
            StringAssert.Contains("Move or rename", e.Message);
        }

        [Test]
        public void Check_FileReplacedByTheUserSinceTheLastBake_Refused()
        {
            // Same path, another GUID: the user deleted the baked mesh and saved their own there.
            var files = new Dictionary<string, string> { { Mesh, "another" }, { Data, "g-" + Data } };
            var e = Assert.Throws<BakeException>(() => Check(EarlierBake(Mesh, Data, Prefab), files));
            Assert.AreEqual(Mesh, e.Subject);
        }

        [Test]
        public void Check_FileUnityHasNotImported_Refused()
        {
            var files = new Dictionary<string, string> { { Mesh, "" } };
            Assert.Throws<BakeException>(() => Check(null, files));
        }

        [Test]
        public void Check_CopiedDataAsset_LedgerNotTrusted()
        {
            // A duplicate of the data asset has a new GUID, so its ledger does not list it.
            var files = new Dictionary<string, string> { { Mesh, "g-" + Mesh }, { Data, "copy-guid" } };
            var e = Assert.Throws<BakeException>(() => Check(EarlierBake(Mesh, Data, Prefab), files));
            Assert.AreEqual(Mesh, e.Subject);
        }

        [Test]
        public void Check_DataOfAnotherSource_RefusedNamingIt()
        {
            var ledger = EarlierBake(Mesh, Data, Prefab);
            ledger.SourcePath = "Assets/Fox.prefab";
            ledger.SourceGuid = "other";
            var files = new Dictionary<string, string> { { Data, "g-" + Data } };
            var e = Assert.Throws<BakeException>(() => Check(ledger, files));
            Assert.AreEqual(Data, e.Subject);
            StringAssert.Contains("Assets/Fox.prefab", e.Message);
        }

        [Test]
        public void Check_OutputsNoLongerMade_AreStaleOnlyWhileTheyHoldTheBakedAsset()
        {
            const string oldMap = "Assets/Fox/Fox_Atlas_AnimMap_RGB24.asset";
            const string replaced = "Assets/Fox/Fox_AnimMesh_3Copies.asset";
            var files = new Dictionary<string, string> { { Data, "g-" + Data }, { oldMap, "g-" + oldMap }, { replaced, "user" } };
            var plan = Check(EarlierBake(oldMap, replaced, Data), files);
            Assert.AreEqual(new[] { oldMap }, plan.Stale.ToArray());
        }

        [Test]
        public void Check_PathsCompareIgnoringCase()
        {
            var files = new Dictionary<string, string> { { Mesh, "g-" + Mesh.ToLowerInvariant() }, { Data, "g-" + Data } };
            var ledger = new BakeLedger { SourcePath = Source, SourceGuid = SourceGuid };
            ledger.Add(Mesh.ToLowerInvariant(), "g-" + Mesh.ToLowerInvariant());
            ledger.Add(Data, "g-" + Data);
            Assert.AreEqual(OutputAction.Update, Check(ledger, files).Actions[Mesh]);
        }

        [Test]
        public void Check_TwoTargetsOnOnePath_Refused()
        {
            var targets = new List<OutputAsset> { new OutputAsset(OutputKind.Material, "Assets/Fox/A.mat"), new OutputAsset(OutputKind.Material, "Assets/Fox/a.mat") };
            Assert.Throws<BakeException>(() => Check(null, new Dictionary<string, string>(), targets));
        }
    }
}

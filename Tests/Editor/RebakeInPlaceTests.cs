using NUnit.Framework;
using UnityEditor;
using UnityEngine;

namespace GPUAnimBaker.Editor.Tests
{
    // Unity-only: runs in the Unity Test Runner (EditMode); compiled offline against the stubs.
    // The ownership decisions are tested under mono in Tests/Core/OutputOwnershipTests.cs.
    public class RebakeInPlaceTests
    {
        const string Root = "Assets/GPUAnimBakerTests_Temp";
        const string Model = Root + "/Fox.fbx";
        const string Folder = Root + "/Fox";

        [SetUp]
        public void SetUp()
        {
            // A folder left by an aborted run would make CreateFolder pick another name.
            AssetDatabase.DeleteAsset(Root);
            AssetDatabase.CreateFolder("Assets", "GPUAnimBakerTests_Temp");
            AssetDatabase.CreateFolder(Root, "Fox");
        }

        [TearDown]
        public void TearDown()
        {
            AssetDatabase.DeleteAsset(Root);
        }

        static BakePlan Plan(out ModelFacts facts)
        {
            var request = new BakeRequest();
            facts = request.Model;
            facts.AssetPath = Model;
            facts.AssetGuid = "0123456789abcdef0123456789abcdef";
            facts.SkinnedRenderers = 1;
            facts.VertexCount = 3;
            facts.HasAnimation = true;
            facts.Materials.Add("Body");
            facts.Clips.Add(new ClipChoice { Name = "Run", Length = 1f, FrameRate = 4f, Loop = true });
            return request.Plan();
        }

        [Test]
        public void Store_Update_KeepsTheGuidAndTakesTheNewContent()
        {
            var path = Folder + "/Fox_AnimMesh.asset";
            BakeAssetWriter.Store(new Mesh { name = "Fox_AnimMesh" }, path, OutputAction.Create);
            var guid = AssetDatabase.AssetPathToGUID(path);
            var fresh = MeshAssets.Create(MeshBuilder.Build(Model, new[] { Part() }, new float[9],
                new Bounds3 { MaxX = 1, MaxY = 1, MaxZ = 1 }, new MeshBuildSettings()), "Fox_AnimMesh");
            var stored = BakeAssetWriter.Store(fresh, path, OutputAction.Update);
            Assert.AreEqual(guid, AssetDatabase.AssetPathToGUID(path));
            Assert.AreEqual(3, stored.vertexCount);
            Assert.AreSame(stored, AssetDatabase.LoadAssetAtPath<Mesh>(path));
        }

        [Test]
        public void CheckOutputs_UsersFileAtATargetPath_RefusedAndLeftUntouched()
        {
            var plan = Plan(out var facts);
            var mine = Folder + "/Fox_AnimMesh.asset";
            var users = new Mesh { name = "Mine" };
            AssetDatabase.CreateAsset(users, mine);
            var e = Assert.Throws<BakeException>(() => ModelBaker.CheckOutputs(facts, plan));
            Assert.AreEqual(mine, e.Subject);
            Assert.AreSame(users, AssetDatabase.LoadAssetAtPath<Mesh>(mine));
        }

        [Test]
        public void CheckOutputs_FirstBake_CreatesEverything()
        {
            var plan = Plan(out var facts);
            var ownership = ModelBaker.CheckOutputs(facts, plan);
            foreach (var output in plan.Outputs) Assert.AreEqual(OutputAction.Create, ownership.Actions[output.Path]);
        }

        [Test]
        public void PrefabSave_Update_KeepsTheGuidAndWhatTheArtistAdded()
        {
            var path = Folder + "/Fox_GPUAnim.prefab";
            var first = new Mesh { name = "First" };
            AssetDatabase.CreateAsset(first, Folder + "/First.asset");
            PrefabBuilder.Save(path, OutputAction.Create, "Fox_GPUAnim", first, new Material[0], null, Vector3.one);
            var guid = AssetDatabase.AssetPathToGUID(path);
            var contents = PrefabUtility.LoadPrefabContents(path);
            contents.AddComponent<Animation>();
            PrefabUtility.SaveAsPrefabAsset(contents, path);
            PrefabUtility.UnloadPrefabContents(contents);

            var second = new Mesh { name = "Second" };
            AssetDatabase.CreateAsset(second, Folder + "/Second.asset");
            var saved = PrefabBuilder.Save(path, OutputAction.Update, "Fox_GPUAnim", second, new Material[0], null, Vector3.one);
            Assert.AreEqual(guid, AssetDatabase.AssetPathToGUID(path));
            Assert.AreSame(second, saved.GetComponent<MeshFilter>().sharedMesh);
            Assert.IsNotNull(saved.GetComponent<Animation>());
        }

        static MeshPart Part()
        {
            var part = new MeshPart { Name = "Body", VertexCount = 3 };
            part.Submeshes.Add(new[] { 0, 1, 2 });
            part.Materials.Add(0);
            return part;
        }
    }
}

using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class BakeRequestTests
    {
        static BakeRequest Fox()
        {
            var request = new BakeRequest();
            var model = request.Model;
            model.AssetPath = "Assets/Models/Fox.fbx";
            model.SkinnedRenderers = 1;
            model.VertexCount = 1728;
            model.IndexCount = 3000;
            model.HasAnimation = true;
            model.Materials.Add("Fox_Material");
            model.Clips.Add(new ClipChoice { Name = "Run", Length = 1.1583333f, FrameRate = 24f, Loop = true });
            model.Clips.Add(new ClipChoice { Name = "Survey", Length = 3.4166667f, FrameRate = 24f, Loop = true });
            return request;
        }

        [Test]
        public void Plan_FramesLayoutAndOutputs()
        {
            var plan = Fox().Plan();
            Assert.AreEqual("Fox", plan.ModelName);
            Assert.AreEqual(2, plan.Clips.Count);
            Assert.AreEqual(32, plan.FramePlans[0].FrameCount);
            Assert.AreEqual(64, plan.FramePlans[1].FrameCount);
            Assert.AreEqual(2, plan.Layout.Maps.Length);
            Assert.IsFalse(plan.Uses32BitIndices);
            Assert.AreEqual("Assets/Models/Fox/Fox_Run_AnimMap_RGB24.asset", plan.Outputs[0].Path);
        }

        [Test]
        public void Plan_UntickedAndNonLegacyClips_AreLeftOut()
        {
            var request = Fox();
            request.Model.Clips[0].Include = false;
            request.Model.Clips.Add(new ClipChoice { Name = "Take 001", Length = 1f, FrameRate = 30f, Legacy = false });
            var plan = request.Plan();
            Assert.AreEqual(1, plan.Clips.Count);
            Assert.AreEqual("Survey", plan.Clips[0].Name);
        }

        [Test]
        public void Plan_SampleRateOverride_ChangesFramesAndReachesTheManifest()
        {
            var request = Fox();
            foreach (var clip in request.Model.Clips) clip.SampleRate = 60f;
            var plan = request.Plan();
            Assert.AreEqual(64, plan.FramePlans[0].FrameCount);
            Assert.AreEqual(60f, plan.SampleRate);
            request.Model.Clips[1].SampleRate = 0f;
            Assert.AreEqual(0f, request.Plan().SampleRate);
        }

        [Test]
        public void Plan_NoSkinnedMeshRenderer_NamesTheAssetAndTheFix()
        {
            var request = Fox();
            request.Model.SkinnedRenderers = 0;
            var e = Assert.Throws<BakeException>(() => request.Plan());
            Assert.AreEqual("Assets/Models/Fox.fbx", e.Subject);
            StringAssert.Contains("no SkinnedMeshRenderer", e.Message);
            StringAssert.Contains("Pick the model", e.Message);
        }

        [Test]
        public void Plan_NoLegacyClip_OffersToNormalize()
        {
            var request = Fox();
            foreach (var clip in request.Model.Clips) clip.Legacy = false;
            var e = Assert.Throws<BakeException>(() => request.Plan());
            Assert.AreEqual("Assets/Models/Fox.fbx", e.Subject);
            StringAssert.Contains("no Legacy animation clip", e.Message);
            StringAssert.Contains("Normalize import settings", e.Message);
        }

        [Test]
        public void Plan_NoAnimationComponent_OffersToNormalize()
        {
            var request = Fox();
            request.Model.HasAnimation = false;
            StringAssert.Contains("Normalize import settings", Assert.Throws<BakeException>(() => request.Plan()).Message);
        }

        [Test]
        public void Plan_ZeroLengthClip_NamesTheClipAndTheAsset()
        {
            var request = Fox();
            request.Model.Clips[1].Length = 0f;
            var e = Assert.Throws<BakeException>(() => request.Plan());
            Assert.AreEqual("clip 'Survey' of Assets/Models/Fox.fbx", e.Subject);
            StringAssert.Contains("greater than 0", e.Message);
            StringAssert.Contains("untick the clip", e.Message);
        }

        [Test]
        public void Plan_NothingIncluded_Throws()
        {
            var request = Fox();
            foreach (var clip in request.Model.Clips) clip.Include = false;
            StringAssert.Contains("tick at least one clip", Assert.Throws<BakeException>(() => request.Plan()).Message);
        }

        [Test]
        public void Plan_VerticesTimesCopiesBeyondTheIndexFormat_NamesTheAsset()
        {
            var request = Fox();
            request.Model.VertexCount = 2100;
            request.Mesh.Copies = 32;
            request.Mesh.Allow32BitIndices = false;
            var e = Assert.Throws<BakeException>(() => request.Plan());
            Assert.AreEqual("Assets/Models/Fox.fbx", e.Subject);
            StringAssert.Contains("31 or less", e.Message);
            request.Mesh.Allow32BitIndices = true;
            Assert.IsTrue(request.Plan().Uses32BitIndices);
        }

        [Test]
        public void Plan_MapTooTall_NamesTheAssetAndTheClip()
        {
            var request = Fox();
            request.Settings.Layout = Layout.Atlas;
            request.Settings.MaxWidth = 16;
            foreach (var clip in request.Model.Clips) clip.SampleRate = 1000f;
            var e = Assert.Throws<BakeException>(() => request.Plan());
            Assert.AreEqual("Assets/Models/Fox.fbx", e.Subject);
            StringAssert.Contains("Run", e.Message);
            StringAssert.Contains("16384", e.Message);
        }

        [Test]
        public void Plan_ModelInAPackage_RefusedAsReadOnly()
        {
            var request = Fox();
            request.Model.AssetPath = "Packages/com.art/Fox.fbx";
            StringAssert.Contains("read-only", Assert.Throws<BakeException>(() => request.Plan()).Message);
        }
    }
}

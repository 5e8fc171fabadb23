using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class BuildGuardTests
    {
        // VertexChannelCompressionFlags: Normal 2, Tangent 4, Color 8, TexCoord0 16, TexCoord1 32, TexCoord2 64, TexCoord3 128.
        const int TexCoord2 = 64;
        const int EverythingButTexCoord2 = 2 | 4 | 8 | 16 | 32 | 128;

        static readonly BakedMeshRecord Big = new BakedMeshRecord("Assets/Fox/Fox_AnimData.asset", 5000, 1);
        static readonly BakedMeshRecord Small = new BakedMeshRecord("Assets/Bat/Bat_AnimData.asset", 2049, 3);

        [Test]
        public void Problems_CompressedUv3WithIdsBeyond2048_FailsNamingTheAssetAndTheFix()
        {
            var problems = BuildGuard.Problems(new PlayerMeshSettings { VertexCompressionMask = TexCoord2 }, new[] { Big });
            Assert.AreEqual(1, problems.Count);
            StringAssert.StartsWith("Assets/Fox/Fox_AnimData.asset: ", problems[0]);
            StringAssert.Contains("TexCoord2", problems[0]);
            StringAssert.Contains("up to 4999", problems[0]);
            StringAssert.Contains("Vertex Compression", problems[0]);
        }

        [Test]
        public void Problems_CompressedUv3WithIdsUpTo2048_Passes()
        {
            // Ids 0..2048 are exact in half floats, so they survive compression.
            Assert.AreEqual(0, BuildGuard.Problems(new PlayerMeshSettings { VertexCompressionMask = TexCoord2 }, new[] { Small }).Count);
        }

        [Test]
        public void Problems_OtherChannelsCompressed_Passes()
        {
            Assert.AreEqual(0, BuildGuard.Problems(new PlayerMeshSettings { VertexCompressionMask = EverythingButTexCoord2 }, new[] { Big }).Count);
        }

        [Test]
        public void Problems_OptimizeMeshData_Fails()
        {
            var problems = BuildGuard.Problems(new PlayerMeshSettings { VertexCompressionMask = 0, StripUnusedMeshComponents = true }, new[] { Small });
            Assert.AreEqual(1, problems.Count);
            StringAssert.Contains("Optimize Mesh Data", problems[0]);
            StringAssert.Contains("uv3", problems[0]);
        }

        [Test]
        public void Problems_IdsInAChannelCompressionNeverTouches_Passes()
        {
            var record = new BakedMeshRecord("Assets/Fox/Fox_AnimData.asset", 5000, 1, 4);
            Assert.AreEqual(0, BuildGuard.Problems(new PlayerMeshSettings { VertexCompressionMask = -1 }, new[] { record }).Count);
        }

        [Test]
        public void Problems_UnreadableMask_NotChecked()
        {
            Assert.AreEqual(0, BuildGuard.Problems(new PlayerMeshSettings(), new[] { Big }).Count);
        }

        [Test]
        public void HalfExactIntegers_MatchesHalfFloatPrecision()
        {
            Assert.AreEqual(2048f, HalfFloat.ToFloat(HalfFloat.FromFloat(BuildGuard.HalfExactIntegers)));
            Assert.AreNotEqual(2049f, HalfFloat.ToFloat(HalfFloat.FromFloat(BuildGuard.HalfExactIntegers + 1)));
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

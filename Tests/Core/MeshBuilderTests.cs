using System;
using System.Collections.Generic;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class MeshBuilderTests
    {
        /// <summary>A part of <paramref name="vertices"/> vertices, one triangle per submesh, with uv, normals and uv3 data.</summary>
        static MeshPart Part(string name, int vertices, params int[] materials)
        {
            var part = new MeshPart { Name = name, VertexCount = vertices, Normals = new float[3 * vertices] };
            part.Uvs[0] = new float[2 * vertices];
            part.UvDimensions[0] = 2;
            for (var v = 0; v < vertices; v++)
            {
                part.Uvs[0][2 * v] = v;
                part.Normals[3 * v + 1] = 1f;
            }
            part.Uvs[2] = new float[2 * vertices];
            part.UvDimensions[2] = 2;
            foreach (var material in materials)
            {
                part.Submeshes.Add(new[] { 0, 1, 2 });
                part.Materials.Add(material);
            }
            return part;
        }

        static void AssertNote(BakedMesh mesh, string words)
        {
            foreach (var note in mesh.Notes)
                if (note.Contains(words)) return;
            Assert.Fail($"no note contains '{words}': {string.Join(" | ", mesh.Notes.ToArray())}");
        }

        static Bounds3 Box(double min, double max) =>
            new Bounds3 { MinX = min, MinY = min, MinZ = min, MaxX = max, MaxY = max, MaxZ = max };

        static BakedMesh Build(IList<MeshPart> parts, MeshBuildSettings settings, Bounds3? bounds = null)
        {
            var count = 0;
            foreach (var part in parts) count += part.VertexCount;
            var rest = new float[3 * count];
            for (var i = 0; i < rest.Length; i++) rest[i] = i;
            return MeshBuilder.Build("Assets/Fox.fbx", parts, rest, bounds ?? Box(-1, 1), settings);
        }

        [Test]
        public void Build_Uv3HoldsVertexIdAndCopyIndex()
        {
            var mesh = Build(new[] { Part("A", 3, 0), Part("B", 4, 0) }, new MeshBuildSettings { Copies = 3 });
            Assert.AreEqual(7, mesh.BaseVertexCount);
            Assert.AreEqual(21, mesh.VertexCount);
            for (var c = 0; c < 3; c++)
                for (var v = 0; v < 7; v++)
                {
                    Assert.AreEqual((float)v, mesh.VertexIds[2 * (7 * c + v)], "id");
                    Assert.AreEqual((float)c, mesh.VertexIds[2 * (7 * c + v) + 1], "copy");
                }
        }

        [Test]
        public void Build_CopiesShareTheRestPositions()
        {
            var mesh = Build(new[] { Part("A", 3, 0) }, new MeshBuildSettings { Copies = 2 });
            for (var i = 0; i < 9; i++) Assert.AreEqual(mesh.Positions[i], mesh.Positions[9 + i]);
        }

        [Test]
        public void Build_OneSubmeshPerMaterial_CopiesOldestFirstLivePoseLast()
        {
            // Renderer A uses materials 0 and 1; renderer B (vertices 3..6) uses material 0.
            var mesh = Build(new[] { Part("A", 3, 0, 1), Part("B", 4, 0) }, new MeshBuildSettings { Copies = 2 });
            Assert.AreEqual(new[] { 0, 1 }, mesh.Materials);
            Assert.AreEqual(2, mesh.Submeshes.Length);
            // Material 0: copy 1 (A, then B), then copy 0 (A, then B).
            Assert.AreEqual(new[] { 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5 }, mesh.Submeshes[0]);
            Assert.AreEqual(new[] { 7, 8, 9, 0, 1, 2 }, mesh.Submeshes[1]);
        }

        [Test]
        public void Build_MaterialsInFirstSeenOrder()
        {
            var mesh = Build(new[] { Part("A", 3, 4), Part("B", 3, 2, 4) }, new MeshBuildSettings());
            Assert.AreEqual(new[] { 4, 2 }, mesh.Materials);
        }

        [Test]
        public void Build_Default_KeepsUvOnly()
        {
            var mesh = Build(new[] { Part("A", 3, 0) }, new MeshBuildSettings());
            Assert.AreEqual(MeshChannels.Uv, mesh.Kept);
            Assert.IsNull(mesh.Normals);
            Assert.IsNull(mesh.Tangents);
            Assert.IsNull(mesh.Colors);
            Assert.AreEqual(new[] { 0f, 0f, 1f, 0f, 2f, 0f }, mesh.Uvs[0]);
            Assert.IsNull(mesh.Uvs[1]);
        }

        [Test]
        public void Build_SourceUv3_IsDroppedWithANote()
        {
            var mesh = Build(new[] { Part("A", 3, 0) }, new MeshBuildSettings { Keep = MeshChannels.Uv | MeshChannels.Uv2 | MeshChannels.Uv4 });
            Assert.IsNull(mesh.Uvs[2]);
            AssertNote(mesh, "uv3 of A");
        }

        [Test]
        public void Build_TickedNormals_AreKeptForEveryCopy()
        {
            var mesh = Build(new[] { Part("A", 3, 0) }, new MeshBuildSettings { Keep = MeshChannels.Normals, Copies = 2 });
            Assert.AreEqual(MeshChannels.Normals, mesh.Kept);
            Assert.AreEqual(18, mesh.Normals.Length);
            Assert.AreEqual(1f, mesh.Normals[9 + 1]);
            Assert.IsNull(mesh.Uvs[0]);
        }

        [Test]
        public void Build_ChannelMissingInOnePart_FilledWithDefaultsAndNoted()
        {
            var a = Part("A", 3, 0);
            var b = Part("B", 3, 0);
            a.Colors = new float[12];
            var mesh = Build(new[] { a, b }, new MeshBuildSettings { Keep = MeshChannels.Colors });
            Assert.AreEqual(24, mesh.Colors.Length);
            Assert.AreEqual(new[] { 1f, 1f, 1f, 1f }, new[] { mesh.Colors[12], mesh.Colors[13], mesh.Colors[14], mesh.Colors[15] });
            AssertNote(mesh, "B had none");
        }

        [Test]
        public void Build_ChannelAbsentEverywhere_IsNotKept()
        {
            var mesh = Build(new[] { Part("A", 3, 0) }, new MeshBuildSettings { Keep = MeshChannels.Tangents });
            Assert.IsNull(mesh.Tangents);
            Assert.AreEqual(MeshChannels.None, mesh.Kept);
            AssertNote(mesh, "tangents");
        }

        [Test]
        public void Build_UvOfDifferentWidths_PaddedToTheWidest()
        {
            var a = Part("A", 3, 0);
            var b = Part("B", 3, 0);
            b.Uvs[0] = new float[] { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12 };
            b.UvDimensions[0] = 4;
            var mesh = Build(new[] { a, b }, new MeshBuildSettings());
            Assert.AreEqual(4, mesh.UvDimensions[0]);
            Assert.AreEqual(new[] { 1f, 0f, 0f, 0f }, new[] { mesh.Uvs[0][4], mesh.Uvs[0][5], mesh.Uvs[0][6], mesh.Uvs[0][7] });
            Assert.AreEqual(1f, mesh.Uvs[0][12]);
        }

        [Test]
        public void Build_BoundsHoldEveryFrameAndOffsetStep()
        {
            var settings = new MeshBuildSettings { Copies = 3, MaxOffsetStepX = -2f, MaxOffsetStepZ = 0.5f };
            var mesh = Build(new[] { Part("A", 3, 0) }, settings, Box(-1, 1));
            Assert.AreEqual(-5.0, mesh.Bounds.MinX, 1e-6);
            Assert.AreEqual(1.0, mesh.Bounds.MaxX, 1e-6);
            Assert.AreEqual(-1.0, mesh.Bounds.MinY, 1e-6);
            Assert.AreEqual(1.0, mesh.Bounds.MaxY, 1e-6);
            Assert.AreEqual(2.0, mesh.Bounds.MaxZ, 1e-6);
        }

        [Test]
        public void Build_NoTrail_BoundsAreTheAnimationBounds()
        {
            var mesh = Build(new[] { Part("A", 3, 0) }, new MeshBuildSettings { MaxOffsetStepX = 100f }, Box(-3, 4));
            Assert.AreEqual(-3.0, mesh.Bounds.MinX);
            Assert.AreEqual(4.0, mesh.Bounds.MaxX);
        }

        [TestCase(2047, 32, false)]
        [TestCase(2048, 32, true)]
        [TestCase(65535, 1, false)]
        [TestCase(65536, 1, true)]
        public void Needs32Bit_SixteenBitUpTo65535Vertices(int vertices, int copies, bool expected)
        {
            Assert.AreEqual(expected, IndexFormatRule.Needs32Bit("Assets/Fox.fbx", vertices, copies, true));
        }

        [Test]
        public void Needs32Bit_NotAllowed_ThrowsNamingTheAssetAndTheFittingCopyCount()
        {
            var e = Assert.Throws<BakeException>(() => IndexFormatRule.Needs32Bit("Assets/Fox.fbx", 2100, 32, false));
            Assert.AreEqual("Assets/Fox.fbx", e.Subject);
            StringAssert.Contains("2100 vertices x 32 copies = 67200", e.Message);
            StringAssert.Contains("31 or less", e.Message);
            StringAssert.Contains("allow 32-bit indices", e.Message);
        }

        [Test]
        public void Needs32Bit_BeyondAnyIndexFormat_Throws()
        {
            var e = Assert.Throws<BakeException>(() => IndexFormatRule.Needs32Bit("Assets/Big.fbx", 10000000, 2, true));
            StringAssert.Contains("more than a baked mesh may have", e.Message);
        }

        [TestCase(0)]
        [TestCase(33)]
        public void Needs32Bit_CopiesOutOfRange_Throws(int copies)
        {
            var e = Assert.Throws<BakeException>(() => IndexFormatRule.Needs32Bit("Assets/Fox.fbx", 10, copies, true));
            StringAssert.Contains("copy count", e.Message);
        }

        [Test]
        public void Build_UsesTheIndexRule()
        {
            Assert.IsTrue(Build(new[] { Part("A", 40000, 0) }, new MeshBuildSettings { Copies = 2 }).Uses32BitIndices);
            Assert.IsFalse(Build(new[] { Part("A", 30000, 0) }, new MeshBuildSettings { Copies = 2 }).Uses32BitIndices);
            Assert.Throws<BakeException>(() => Build(new[] { Part("A", 40000, 0) }, new MeshBuildSettings { Copies = 2, Allow32BitIndices = false }));
        }

        [Test]
        public void Build_TriangleOutOfRange_ThrowsNamingThePart()
        {
            var part = Part("Body", 3, 0);
            part.Submeshes[0] = new[] { 0, 1, 3 };
            var e = Assert.Throws<BakeException>(() => Build(new[] { part }, new MeshBuildSettings()));
            Assert.AreEqual("Body", e.Subject);
        }

        [Test]
        public void Build_NoParts_ThrowsNoSkinnedMesh()
        {
            var e = Assert.Throws<BakeException>(() =>
                MeshBuilder.Build("Assets/Rock.fbx", new MeshPart[0], new float[0], Box(0, 1), new MeshBuildSettings()));
            StringAssert.Contains("SkinnedMeshRenderer", e.Message);
        }

        [Test]
        public void ChannelNames_ParseAndDescribe()
        {
            Assert.IsTrue(MeshChannelNames.TryParse("normals, uv,uv8", out var channels, out _));
            Assert.AreEqual(MeshChannels.Normals | MeshChannels.Uv | MeshChannels.Uv8, channels);
            Assert.AreEqual("normals, uv, uv8", MeshChannelNames.Describe(channels));
            Assert.AreEqual("none", MeshChannelNames.Describe(MeshChannels.None));
            Assert.IsFalse(MeshChannelNames.TryParse("uv3", out _, out var error));
            StringAssert.Contains("vertex ids", error);
            Assert.AreEqual(3, MeshChannels.Uv4.UvChannel());
            Assert.AreEqual(MeshChannels.None, MeshChannelNames.FromUvChannel(2));
        }
    }
}

using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.Rendering;

namespace GPUAnimBaker.Editor.Tests
{
    // Unity-only: runs in the Unity Test Runner (EditMode); compiled offline against the stubs.
    // The merged-mesh decisions are tested under mono in Tests/Core/MeshBuilderTests.cs.
    public class MeshAssetsTests
    {
        Mesh mesh;

        [TearDown]
        public void TearDown()
        {
            if (mesh != null) Object.DestroyImmediate(mesh);
        }

        static BakedMesh Baked(int vertices, int copies, MeshChannels keep)
        {
            var part = new MeshPart { Name = "Body", VertexCount = vertices, Normals = new float[3 * vertices] };
            part.Uvs[0] = new float[2 * vertices];
            part.UvDimensions[0] = 2;
            part.Submeshes.Add(new[] { 0, 1, 2 });
            part.Materials.Add(0);
            var bounds = new Bounds3 { MinX = -1, MinY = 0, MinZ = -1, MaxX = 1, MaxY = 2, MaxZ = 1 };
            return MeshBuilder.Build("Assets/Fox.fbx", new[] { part }, new float[3 * vertices], bounds,
                new MeshBuildSettings { Copies = copies, Keep = keep, MaxOffsetStepY = 1f });
        }

        [Test]
        public void Create_Uv3HoldsIdAndCopy_OneSubmeshPerMaterial()
        {
            mesh = MeshAssets.Create(Baked(3, 2, MeshChannels.Uv), "Fox_AnimMesh_2Copies");
            Assert.AreEqual(6, mesh.vertexCount);
            Assert.AreEqual(1, mesh.subMeshCount);
            Assert.AreEqual(IndexFormat.UInt16, mesh.indexFormat);
            var ids = new List<Vector4>();
            mesh.GetUVs(MeshChannelNames.VertexIdUvChannel, ids);
            Assert.AreEqual(2f, ids[5].x);
            Assert.AreEqual(1f, ids[5].y);
            Assert.AreEqual(new[] { 3, 4, 5, 0, 1, 2 }, mesh.GetTriangles(0));
        }

        [Test]
        public void Create_BoundsHoldTheTrail()
        {
            mesh = MeshAssets.Create(Baked(3, 3, MeshChannels.Uv), "Fox_AnimMesh_3Copies");
            Assert.AreEqual(4f, mesh.bounds.center.y + 0.5f * mesh.bounds.size.y, 1e-5f);
        }

        [Test]
        public void Create_StripsUnkeptChannels()
        {
            mesh = MeshAssets.Create(Baked(3, 1, MeshChannels.Uv), "Fox_AnimMesh");
            Assert.IsFalse(mesh.HasVertexAttribute(VertexAttribute.Normal));
            Assert.IsTrue(mesh.HasVertexAttribute(VertexAttribute.TexCoord0));
            Assert.IsFalse(mesh.HasVertexAttribute(VertexAttribute.TexCoord1));
            mesh = MeshAssets.Create(Baked(3, 1, MeshChannels.Normals), "Fox_AnimMesh");
            Assert.IsTrue(mesh.HasVertexAttribute(VertexAttribute.Normal));
            Assert.IsFalse(mesh.HasVertexAttribute(VertexAttribute.TexCoord0));
        }

        [Test]
        public void Create_IdsFitHalfFloats_SavedNotReadable_DataStillThereInTheEditor()
        {
            mesh = MeshAssets.Create(Baked(3, 2, MeshChannels.Uv), "Fox_AnimMesh_2Copies");
            Assert.AreEqual(false, ReadWriteFlag.Get(mesh));
            // The Editor reads a non-readable mesh outside Play mode: the data is kept for the asset.
            var ids = new List<Vector4>();
            mesh.GetUVs(MeshChannelNames.VertexIdUvChannel, ids);
            Assert.AreEqual(6, ids.Count);
            Assert.AreEqual(2f, ids[5].x);
        }

        [Test]
        public void Create_IdsBeyondHalfFloats_SavedReadable()
        {
            mesh = MeshAssets.Create(Baked(2050, 1, MeshChannels.None), "Fox_AnimMesh");
            Assert.AreEqual(true, ReadWriteFlag.Get(mesh));
        }

        [Test]
        public void Create_KeepReadable_SavedReadable()
        {
            mesh = MeshAssets.Create(Baked(3, 1, MeshChannels.Uv), "Fox_AnimMesh", keepReadable: true);
            Assert.AreEqual(true, ReadWriteFlag.Get(mesh));
        }

        [Test]
        public void Create_ManyVertices_Uses32BitIndices()
        {
            mesh = MeshAssets.Create(Baked(40000, 2, MeshChannels.None), "Fox_AnimMesh_2Copies");
            Assert.AreEqual(IndexFormat.UInt32, mesh.indexFormat);
        }
    }
}

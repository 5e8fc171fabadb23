using System.Collections.Generic;
using UnityEngine;
using UnityEngine.Rendering;

namespace GPUAnimBaker.Editor
{
    /// <summary>Turns the core's merged mesh into a Unity Mesh: uv3 = (vertex id, copy index), one submesh per material.</summary>
    static class MeshAssets
    {
        public static Mesh Create(BakedMesh baked, string name)
        {
            var mesh = new Mesh { name = name };
            // The index format must be set before the triangles.
            mesh.indexFormat = baked.Uses32BitIndices ? IndexFormat.UInt32 : IndexFormat.UInt16;
            var n = baked.VertexCount;
            mesh.SetVertices(Vectors3(baked.Positions, n));
            if (baked.Normals != null) mesh.SetNormals(Vectors3(baked.Normals, n));
            if (baked.Tangents != null) mesh.SetTangents(Vectors4(baked.Tangents, 4, n));
            if (baked.Colors != null)
            {
                var colors = new List<Color>(n);
                for (var i = 0; i < n; i++)
                    colors.Add(new Color(baked.Colors[4 * i], baked.Colors[4 * i + 1], baked.Colors[4 * i + 2], baked.Colors[4 * i + 3]));
                mesh.SetColors(colors);
            }
            for (var channel = 0; channel < 8; channel++)
                if (baked.Uvs[channel] != null) SetUvs(mesh, channel, baked.Uvs[channel], baked.UvDimensions[channel], n);
            SetUvs(mesh, MeshChannelNames.VertexIdUvChannel, baked.VertexIds, 2, n);

            mesh.subMeshCount = baked.Submeshes.Length;
            for (var s = 0; s < baked.Submeshes.Length; s++) mesh.SetTriangles(baked.Submeshes[s], s, false);
            mesh.bounds = ToBounds(baked.Bounds);
            return mesh;
        }

        public static Bounds ToBounds(Bounds3 b)
        {
            var min = new Vector3((float)b.MinX, (float)b.MinY, (float)b.MinZ);
            var max = new Vector3((float)b.MaxX, (float)b.MaxY, (float)b.MaxZ);
            return new Bounds((min + max) * 0.5f, max - min);
        }

        static void SetUvs(Mesh mesh, int channel, float[] data, int dimension, int n)
        {
            if (dimension == 2)
            {
                var uvs = new List<Vector2>(n);
                for (var i = 0; i < n; i++) uvs.Add(new Vector2(data[2 * i], data[2 * i + 1]));
                mesh.SetUVs(channel, uvs);
            }
            else if (dimension == 3) mesh.SetUVs(channel, Vectors3(data, n));
            else mesh.SetUVs(channel, Vectors4(data, dimension, n));
        }

        static List<Vector3> Vectors3(float[] data, int n)
        {
            var list = new List<Vector3>(n);
            for (var i = 0; i < n; i++) list.Add(new Vector3(data[3 * i], data[3 * i + 1], data[3 * i + 2]));
            return list;
        }

        static List<Vector4> Vectors4(float[] data, int width, int n)
        {
            var list = new List<Vector4>(n);
            for (var i = 0; i < n; i++)
                list.Add(new Vector4(data[width * i], width > 1 ? data[width * i + 1] : 0f, width > 2 ? data[width * i + 2] : 0f,
                    width > 3 ? data[width * i + 3] : 0f));
            return list;
        }
    }
}

using System.Collections.Generic;
using UnityEditor;
using UnityEngine;
using UnityEngine.Rendering;

namespace GPUAnimBaker.Editor
{
    /// <summary>Turns the core's merged mesh into a Unity Mesh: uv3 = (vertex id, copy index), one submesh per material.</summary>
    static class MeshAssets
    {
        /// <summary>
        /// The mesh, with its Read/Write flag as <see cref="Readability.MeshReadable"/> decides: not
        /// readable (no CPU copy in players) unless <paramref name="keepReadable"/> is on or its ids pass
        /// what half floats hold, where Read/Write keeps Vertex Compression off its uv3.
        /// </summary>
        public static Mesh Create(BakedMesh baked, string name, bool keepReadable = false)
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
            ReadWriteFlag.Set(mesh, Readability.MeshReadable(keepReadable, baked.BaseVertexCount, baked.Copies));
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

    /// <summary>
    /// The Read/Write flag Unity saves with a Mesh or Texture2D asset (the serialized m_IsReadable the
    /// Mesh inspector shows and TextCore's font atlas code sets on its Texture2D, 6000.0.22f1
    /// Modules/TextCoreTextEngineEditor/Managed/TextCoreContextMenuItems.cs). Only the flag changes: the
    /// asset keeps its data, which the Editor reads outside Play mode and a player frees after upload.
    /// Mesh.UploadMeshData(true) and Texture2D.Apply(false, true) would instead free the CPU copy at
    /// once (Unity's docs: "frees up system memory copy"), before AssetDatabase.CreateAsset or
    /// EditorUtility.CopySerialized could save it; Texture2D.Apply also throws on a non-readable texture
    /// (Runtime/Export/Graphics/Texture.cs in both tags), so a later re-bake could not fill it again.
    /// </summary>
    static class ReadWriteFlag
    {
        const string Property = "m_IsReadable";

        /// <summary>Sets the flag if it differs; warns (the asset stays as it is) if the property is missing.</summary>
        public static void Set(Object asset, bool readable)
        {
            using (var serialized = new SerializedObject(asset))
            {
                var property = serialized.FindProperty(Property);
                if (property == null)
                {
                    Debug.LogWarning($"GPU Anim Baker: {asset.name} has no {Property}; its Read/Write flag stays as Unity made it");
                    return;
                }
                if (property.boolValue == readable) return;
                property.boolValue = readable;
                serialized.ApplyModifiedPropertiesWithoutUndo();
            }
        }

        /// <summary>The saved flag, or null when the asset has none.</summary>
        public static bool? Get(Object asset)
        {
            using (var serialized = new SerializedObject(asset))
            {
                var property = serialized.FindProperty(Property);
                return property == null ? (bool?)null : property.boolValue;
            }
        }
    }
}

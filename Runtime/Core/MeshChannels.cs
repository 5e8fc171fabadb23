using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>
    /// Vertex channels of the source mesh a bake may keep, named as Unity's <c>Mesh</c> names them.
    /// Positions always come from the map; uv3 always holds the vertex id and copy index.
    /// </summary>
    [Flags]
    public enum MeshChannels
    {
        None = 0,
        Normals = 1 << 0,
        Tangents = 1 << 1,
        Colors = 1 << 2,
        Uv = 1 << 3,
        Uv2 = 1 << 4,
        Uv4 = 1 << 5,
        Uv5 = 1 << 6,
        Uv6 = 1 << 7,
        Uv7 = 1 << 8,
        Uv8 = 1 << 9
    }

    internal static class MeshChannelNames
    {
        /// <summary>
        /// What the GPU animation needs: uv for the colour texture. Normals are left out because they
        /// would be the first frame's and do not follow the animation (the map holds positions only),
        /// and the unlit shader does not read them; tick them for a shader that does.
        /// </summary>
        public const MeshChannels Default = MeshChannels.Uv;

        /// <summary>Unity uv channel (Mesh.SetUVs index) of the vertex id (x) and copy index (y): mesh.uv3, TEXCOORD2.</summary>
        public const int VertexIdUvChannel = 2;

        /// <summary>Every keepable channel, in the order the bake window lists them.</summary>
        public static readonly MeshChannels[] All =
        {
            MeshChannels.Normals, MeshChannels.Tangents, MeshChannels.Colors, MeshChannels.Uv, MeshChannels.Uv2,
            MeshChannels.Uv4, MeshChannels.Uv5, MeshChannels.Uv6, MeshChannels.Uv7, MeshChannels.Uv8
        };

        static readonly string[] Names = { "normals", "tangents", "colors", "uv", "uv2", "uv4", "uv5", "uv6", "uv7", "uv8" };
        static readonly int[] UvChannels = { -1, -1, -1, 0, 1, 3, 4, 5, 6, 7 };

        /// <summary>The name of one channel: <c>normals</c>, <c>uv2</c> and so on.</summary>
        public static string ToName(this MeshChannels channel) => Names[IndexOf(channel)];

        /// <summary>Unity uv channel index (0 for uv, 1 for uv2, 3 for uv4, ...) or -1 for normals, tangents and colors.</summary>
        public static int UvChannel(this MeshChannels channel) => UvChannels[IndexOf(channel)];

        /// <summary>The uv flag of a Unity uv channel index, or None for 2 (vertex ids) and out-of-range indices.</summary>
        public static MeshChannels FromUvChannel(int uvChannel)
        {
            var index = Array.IndexOf(UvChannels, uvChannel);
            return index < 0 ? MeshChannels.None : All[index];
        }

        /// <summary>Comma-separated names of the channels set in <paramref name="channels"/>, or "none".</summary>
        public static string Describe(MeshChannels channels)
        {
            var names = new List<string>();
            foreach (var channel in All)
                if ((channels & channel) != 0) names.Add(channel.ToName());
            return names.Count == 0 ? "none" : string.Join(", ", names.ToArray());
        }

        /// <summary>Parses "normals,uv,uv2" (or "none"); false with the unknown name in <paramref name="error"/>.</summary>
        public static bool TryParse(string text, out MeshChannels channels, out string error)
        {
            channels = MeshChannels.None;
            error = null;
            if (string.IsNullOrEmpty(text) || text.Trim() == "none") return true;
            foreach (var raw in text.Split(','))
            {
                var name = raw.Trim().ToLowerInvariant();
                var index = Array.IndexOf(Names, name);
                if (index < 0)
                {
                    error = $"unknown mesh channel '{raw.Trim()}'; use none or a list of {string.Join(", ", Names)}" +
                            (name == "uv3" ? " (uv3 holds the vertex ids and cannot be kept)" : "");
                    return false;
                }
                channels |= All[index];
            }
            return true;
        }

        static int IndexOf(MeshChannels channel)
        {
            var index = Array.IndexOf(All, channel);
            if (index < 0) throw new ArgumentException($"'{channel}' is not a single mesh channel", nameof(channel));
            return index;
        }
    }
}

using System;

namespace GPUAnimBaker
{
    /// <summary>
    /// Writes positions into map texels, in texel order (row 0 at the bottom, as Unity's Texture2D
    /// raw data): 3 bytes a texel for RGB24 maps, 4 little-endian half floats for RGBAHalf.
    /// </summary>
    internal sealed class PositionEncoder
    {
        readonly Precision precision;
        readonly SamplerParams samplerParams;
        readonly int levels;

        public PositionEncoder(Precision precision, SamplerParams samplerParams)
        {
            this.precision = precision;
            this.samplerParams = samplerParams;
            levels = precision.Levels();
        }

        /// <summary>Bytes one map file of <paramref name="width"/> x <paramref name="height"/> texels takes.</summary>
        public int BytesPerMap(int width, int height) => width * height * MapEncoding.Of(precision).StoredBytesPerTexel;

        /// <summary>Allocates the file buffers of a map set.</summary>
        public byte[][] CreateMaps(int width, int height)
        {
            var maps = new byte[precision.MapsPerSet()][];
            for (var i = 0; i < maps.Length; i++) maps[i] = new byte[BytesPerMap(width, height)];
            return maps;
        }

        /// <summary>Stored integer (0..levels) of coordinate <paramref name="value"/> on an axis: round to nearest, halves up.</summary>
        public int Quantize(int axis, double value)
        {
            var q = Math.Floor(samplerParams.ToStored(axis, value) * levels + 0.5);
            return q > levels ? levels : (int)q;
        }

        /// <summary>
        /// Encodes one frame: <paramref name="xyz"/> holds vertexCount positions (3 floats each),
        /// written at <paramref name="placement"/>'s rows for <paramref name="frame"/> into <paramref name="maps"/>.
        /// </summary>
        public void EncodeFrame(float[] xyz, int frame, ClipPlacement placement, int width, byte[][] maps)
        {
            var vertexCount = xyz.Length / 3;
            var rowStart = placement.FirstRow + frame * placement.RowsPerFrame;
            for (var v = 0; v < vertexCount; v++)
            {
                var texel = (rowStart + v / width) * width + v % width;
                switch (precision)
                {
                    case Precision.Half:
                        WriteHalf(maps[0], texel, xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]);
                        break;
                    case Precision.Rgb24x2:
                        for (var axis = 0; axis < 3; axis++)
                        {
                            var q = Quantize(axis, xyz[3 * v + axis]);
                            maps[0][3 * texel + axis] = (byte)(q >> 8);
                            maps[1][3 * texel + axis] = (byte)(q & 0xFF);
                        }
                        break;
                    default:
                        for (var axis = 0; axis < 3; axis++)
                            maps[0][3 * texel + axis] = (byte)Quantize(axis, xyz[3 * v + axis]);
                        break;
                }
            }
        }

        static void WriteHalf(byte[] map, int texel, float x, float y, float z)
        {
            var i = 8 * texel;
            WriteUInt16(map, i, HalfFloat.FromFloat(x));
            WriteUInt16(map, i + 2, HalfFloat.FromFloat(y));
            WriteUInt16(map, i + 4, HalfFloat.FromFloat(z));
            WriteUInt16(map, i + 6, HalfFloat.FromFloat(1f));
        }

        static void WriteUInt16(byte[] buffer, int index, ushort value)
        {
            buffer[index] = (byte)(value & 0xFF);
            buffer[index + 1] = (byte)(value >> 8);
        }
    }
}

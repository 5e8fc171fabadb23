using System;
using UnityEngine;

namespace GPUAnimBaker
{
    /// <summary>One row of the clip table: where a clip's frames are in its map set, and how it plays.</summary>
    [Serializable]
    public struct GPUAnimClip
    {
        [SerializeField] string name;
        [SerializeField] int map;
        [SerializeField] int firstRow;
        [SerializeField] int frames;
        [SerializeField] int rowsPerFrame;
        [SerializeField] float length;
        [SerializeField] bool loop;

        public GPUAnimClip(string name, int map, int firstRow, int frames, int rowsPerFrame, float length, bool loop)
        {
            this.name = name;
            this.map = map;
            this.firstRow = firstRow;
            this.frames = frames;
            this.rowsPerFrame = rowsPerFrame;
            this.length = length;
            this.loop = loop;
        }

        public string Name => name;

        /// <summary>Index of the clip's map set in <see cref="GPUAnimData.Maps"/>.</summary>
        public int Map => map;

        public int FirstRow => firstRow;
        public int FrameCount => frames;
        public int RowsPerFrame => rowsPerFrame;

        /// <summary>Seconds.</summary>
        public float Length => length;

        /// <summary>Whether the frames were sampled as a loop (the pose at <see cref="Length"/> is frame 0 again).</summary>
        public bool Loop => loop;

        /// <summary>The clip as the core's player schedules it.</summary>
        internal PlayerClip ToPlayerClip() => new PlayerClip(firstRow, frames, rowsPerFrame, loop, length, map);

        /// <summary>The material's <c>_AnimClip</c>: (firstRow, frames, rowsPerFrame, loop ? 1 : 0).</summary>
        public Vector4 ShaderVector => new Vector4(firstRow, frames, rowsPerFrame, loop ? 1f : 0f);
    }
}

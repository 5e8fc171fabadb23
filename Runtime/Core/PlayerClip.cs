namespace GPUAnimBaker
{
    /// <summary>A clip of a bake as the shader plays it: its rows in the map, frame count, length and loop sampling.</summary>
    internal readonly struct PlayerClip
    {
        public readonly int FirstRow;
        public readonly int FrameCount;
        public readonly int RowsPerFrame;
        public readonly bool Loop;
        public readonly float Length;

        /// <summary>Map set of the clip: clips of one map set can cross-fade into each other.</summary>
        public readonly int Map;

        public PlayerClip(int firstRow, int frameCount, int rowsPerFrame, bool loop, float length, int map = 0)
        {
            FirstRow = firstRow;
            FrameCount = frameCount;
            RowsPerFrame = rowsPerFrame;
            Loop = loop;
            Length = length;
            Map = map;
        }

        public bool IsValid => FrameCount > 0 && RowsPerFrame > 0 && Length > 0f;
    }
}

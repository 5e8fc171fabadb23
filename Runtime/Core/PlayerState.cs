namespace GPUAnimBaker
{
    /// <summary>Where a GPUAnimPlayer is in its effect's life: fade-in, loop, end command, fade-out.</summary>
    public enum PlayerState
    {
        /// <summary>Not playing: never started, or faded out.</summary>
        Stopped,
        /// <summary>Fading in after Play().</summary>
        FadeIn,
        /// <summary>Fully visible, playing until End() is called.</summary>
        Loop,
        /// <summary>Fading out after End().</summary>
        FadeOut
    }

    /// <summary>What a player does to its GameObject once it has faded out.</summary>
    public enum StopAction
    {
        None,
        Deactivate,
        Destroy
    }
}

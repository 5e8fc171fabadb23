using System;

namespace GPUAnimBaker
{
    /// <summary>
    /// Bad bake input. The message says what is wrong and what to do; <see cref="Subject"/> names
    /// the asset, clip or file it is about, when known.
    /// </summary>
    public sealed class BakeException : Exception
    {
        public string Subject { get; }

        public BakeException(string message) : base(message) { }

        public BakeException(string subject, string message) : base(message)
        {
            Subject = subject;
        }

        /// <summary>One line: "subject: message", or the message alone.</summary>
        public string OneLine => string.IsNullOrEmpty(Subject) ? Message : Subject + ": " + Message;
    }
}

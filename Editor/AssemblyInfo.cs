using System.Runtime.CompilerServices;

[assembly: InternalsVisibleTo("GPUAnimBaker.Editor.Tests")]

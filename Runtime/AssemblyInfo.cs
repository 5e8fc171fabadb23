using System.Runtime.CompilerServices;

[assembly: InternalsVisibleTo("GPUAnimBaker.Editor")]
[assembly: InternalsVisibleTo("GPUAnimBaker.Editor.Tests")]

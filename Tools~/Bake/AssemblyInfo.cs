using System.Runtime.CompilerServices;

[assembly: InternalsVisibleTo("GPUAnimBaker.Bake.Tests")]

#!/bin/sh
# make test-valgrind: makes a directory of wrappers that run each tool under
# valgrind memcheck (exit status 99 on any error or leak), for the end-to-end
# tests to find first on PATH.  Prints the directory.
set -e
bin=$1
dir=$2
mkdir -p "$dir"
for t in "$bin"/*; do
    name=$(basename "$t")
    cat > "$dir/$name" <<SH
#!/bin/sh
exec valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect "$t" "\$@"
SH
    chmod +x "$dir/$name"
done
echo "$dir"

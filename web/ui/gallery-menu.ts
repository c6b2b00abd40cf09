// The Gallery menu: a <select> of the gallery's models; choosing one opens
// it, and the menu goes back to its prompt so the same model can be chosen again.

export function mountGalleryMenu(select: HTMLSelectElement, models: readonly string[], open: (name: string) => void): void {
  for (const name of models) {
    const option = document.createElement('option');
    option.value = name;
    option.textContent = name.charAt(0).toUpperCase() + name.slice(1);
    select.append(option);
  }
  select.addEventListener('change', () => {
    const name = select.value;
    select.value = '';
    if (name) open(name);
  });
}

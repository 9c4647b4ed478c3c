//! Placeholder: being written (controller issue).
